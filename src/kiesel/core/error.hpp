#pragma once
#include <stdexcept>
#include <string>

#include "kiesel/core/user_text.hpp"

namespace kiesel {

// Error in user input (scene file, STL, CSV, results file). Carries where it
// happened so the CLI can print "file:line: field: why" and exit with code 2.
// The message (what()) shows the file, field and why through printable(), so that
// bytes of a binary input quoted in it reach the terminal as \xNN escapes and a NUL
// cannot cut it short; the accessors return them as given.
class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, std::string field, const std::string& why)
        : std::runtime_error(format(file, line, field, why)),
          file_(std::move(file)),
          line_(line),
          field_(std::move(field)),
          why_(why) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }  // 1-based, 0 when unknown
    const std::string& field() const { return field_; }
    const std::string& why() const { return why_; }

private:
    static std::string format(const std::string& file, int line, const std::string& field, const std::string& why) {
        std::string s = file.empty() ? std::string("<input>") : printable(file);
        if (line > 0) {
            s += ':';
            s += std::to_string(line);
        }
        s += ": ";
        if (!field.empty()) {
            s += '\'';
            s += printable(field);
            s += "': ";
        }
        s += printable(why);
        return s;
    }
    std::string file_;
    int line_;
    std::string field_;
    std::string why_;
};

// Error detected while simulating (numerical blow-up, impossible state).
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The device engine's lists do not fit its memory limit, or an allocation failed. The state
// is sound (unlike a blow-up), so there is no last good state to recompute.
class DeviceMemoryError : public SimulationError {
public:
    using SimulationError::SimulationError;
};

}  // namespace kiesel
