// The error of every input a user gives: a case file, a key of it, a command-line option or a
// library option. Its message reads "FILE: KEY: REASON" (or "FILE: REASON" without a key), and the
// drivers turn it into exit status 2 (CLI) or a ValueError (Python).
#pragma once

#include <stdexcept>
#include <string>

namespace rotorad {

class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, const std::string& key, const std::string& reason)
      : std::runtime_error(key.empty() ? file + ": " + reason : file + ": " + key + ": " + reason),
        file_(file),
        key_(key),
        reason_(reason) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, key_, reason_;
};

// An option of an operation (analysis/) that cannot be used: key() is the option's name as the
// Python module's keyword spells it ("hold", "max_iterations", "tf"), which the command line
// prints as its flag (--max-iterations); file() is "options".
class OptionError : public CaseError {
 public:
  OptionError(const std::string& option, const std::string& reason) : CaseError("options", option, reason) {}
};

}  // namespace rotorad
