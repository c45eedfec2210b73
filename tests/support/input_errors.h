#pragma once
// The message of the InputError a reader throws, for tests that check it.

#include <exception>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"

namespace hexray::test {

/// Calls `read` and returns the InputError's message; a test failure (and "")
/// when it throws something else or nothing. `what` names the call in failures.
template <typename Read>
std::string input_error_of(Read&& read, const std::string& what) {
    try {
        read();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not an InputError: " << e.what();
        return {};
    }
    ADD_FAILURE() << what << " did not throw";
    return {};
}

}  // namespace hexray::test
