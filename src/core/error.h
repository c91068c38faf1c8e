#pragma once
// Errors that reach the user. InputError is bad input (exit 1), UsageError bad command-line
// usage (exit 2). Both carry a message that already reads well on its own.

#include <stdexcept>
#include <string>
#include <vector>

#include "core/file_loc.h"

namespace yuz {

// Bad input: a script, scene, data file or asset. what() is "file:line:column: message".
class InputError : public std::runtime_error {
public:
    InputError(FileLoc loc, const std::string& message);
    explicit InputError(const std::string& message);  // no location (e.g. a missing file)
    const FileLoc& loc() const { return loc_; }
    const std::string& message() const { return message_; }

private:
    FileLoc loc_;
    std::string message_;
};

// Wrong command-line usage.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Severity { Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    FileLoc loc;
    std::string message;
    // "file:line:column: error: message"
    std::string str() const;
};

// Collects every problem instead of stopping at the first, for `yuz check`.
class Diagnostics {
public:
    void error(FileLoc loc, std::string message);
    void warning(FileLoc loc, std::string message);
    void add(Diagnostic d) { items_.push_back(std::move(d)); }
    void append(const Diagnostics& other);

    bool has_errors() const;
    const std::vector<Diagnostic>& items() const { return items_; }
    std::size_t error_count() const;
    std::size_t warning_count() const;

    // Throws an InputError for the first error, if any (its message lists how many more).
    void throw_if_errors() const;

private:
    std::vector<Diagnostic> items_;
};

}  // namespace yuz
