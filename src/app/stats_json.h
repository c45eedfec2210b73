#pragma once
// A flat JSON object, written in the order its fields are added.

#include <string>
#include <string_view>

namespace hexray {

class StatsJson {
public:
    void add(std::string_view key, std::string_view value);
    void add(std::string_view key, const char* value) { add(key, std::string_view(value)); }
    void add(std::string_view key, long long value);
    void add(std::string_view key, int value) { add(key, static_cast<long long>(value)); }
    void add(std::string_view key, double value);
    std::string str() const { return "{" + body_ + "}"; }

private:
    void add_raw(std::string_view key, const std::string& json_value);
    std::string body_;
};

/// `text` as a JSON string literal, quotes included.
std::string json_quote(std::string_view text);

}  // namespace hexray
