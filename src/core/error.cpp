#include "core/error.h"

namespace yuz {

InputError::InputError(FileLoc loc, const std::string& message)
    : std::runtime_error(loc.str() + ": " + message), loc_(std::move(loc)), message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

std::string Diagnostic::str() const {
    return loc.str() + (severity == Severity::Error ? ": error: " : ": warning: ") + message;
}

void Diagnostics::error(FileLoc loc, std::string message) {
    items_.push_back({Severity::Error, std::move(loc), std::move(message)});
}

void Diagnostics::warning(FileLoc loc, std::string message) {
    items_.push_back({Severity::Warning, std::move(loc), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
    std::size_t n = 0;
    for (const auto& d : items_) n += d.severity == Severity::Error;
    return n;
}

std::size_t Diagnostics::warning_count() const { return items_.size() - error_count(); }

void Diagnostics::throw_if_errors() const {
    for (const auto& d : items_) {
        if (d.severity != Severity::Error) continue;
        std::string msg = d.message;
        if (error_count() > 1)
            msg += " (and " + std::to_string(error_count() - 1) + " more errors)";
        throw InputError(d.loc, msg);
    }
}

}  // namespace yuz
