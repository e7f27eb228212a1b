#pragma once
// Error types shared by every layer.
//
//  * InputError   — bad input from the outside world (a file, an option).
//                   Its message always names the file (or option) and the reason,
//                   in the form "PATH: reason". Programs print it as one line and
//                   exit non-zero.
//  * NotImplemented — thrown by the student skeleton in place of a missing body.
//                   The test driver recognises it by the "rasterlab::NotImplemented:"
//                   prefix of what().
#include <stdexcept>
#include <string>

namespace rasterlab {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class InputError : public Error {
public:
    InputError(const std::string& where, const std::string& reason)
        : Error(where + ": " + reason), where_(where), reason_(reason) {}
    const std::string& where() const noexcept { return where_; }
    const std::string& reason() const noexcept { return reason_; }

private:
    std::string where_;
    std::string reason_;
};

class NotImplemented : public std::logic_error {
public:
    // `what` names the lab and the function, e.g. "lab 1: angle_between".
    explicit NotImplemented(const std::string& what)
        : std::logic_error("rasterlab::NotImplemented: " + what) {}
};

}  // namespace rasterlab
