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

// An operation that ran on valid input and could not give its result (a trim that did not
// converge, block initial conditions not found, an integration that failed, a derivative or
// a monodromy matrix that is not finite): the CLI's exit status 1 with the message, Python's
// rotorad.OperationFailed. Not an internal error. Thrown where the failure is found, in any
// layer.
class OperationFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Data a numerical layer was given and cannot use (a selection that defines no model, blocks
// that do not wire, an input signal's text, a hold on an input the trim adjusts): the layer does
// not know the file or key the data came from, so the operation that passed it reports it as a
// CaseError or OptionError with them (analysis/). A precondition of the API that a caller broke
// (a vector of the wrong size, a model that is not a copy) stays std::invalid_argument, an
// internal error.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// An option of an operation (analysis/) that cannot be used: key() is the option's name as the
// Python module's keyword spells it ("hold", "max_iterations", "tf"), which the command line
// prints as its flag (--max-iterations); file() is "options".
class OptionError : public CaseError {
 public:
  OptionError(const std::string& option, const std::string& reason) : CaseError("options", option, reason) {}
};

}  // namespace rotorad
