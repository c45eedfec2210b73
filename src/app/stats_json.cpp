#include "app/stats_json.h"

#include <cmath>
#include <cstdio>

namespace hexray {

std::string json_quote(std::string_view text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    return out + "\"";
}

void StatsJson::add_raw(std::string_view key, const std::string& json_value) {
    if (!body_.empty()) body_ += ", ";
    body_ += json_quote(key) + ": " + json_value;
}

void StatsJson::add(std::string_view key, std::string_view value) { add_raw(key, json_quote(value)); }
void StatsJson::add(std::string_view key, long long value) { add_raw(key, std::to_string(value)); }
void StatsJson::add(std::string_view key, double value) {
    if (!std::isfinite(value)) return add_raw(key, "null");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", value);
    add_raw(key, buf);
}

}  // namespace hexray
