// The subcommands of the `gestalt` command. Each takes its arguments (after the subcommand
// name) and returns the exit code: 0 success, 1 a negative answer (check found problems),
// 2 an error. Errors are thrown (gestalt::Error or UsageError) and reported by main.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gestalt::tools {

// A wrong command line: main prints it with the usage hint and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Args = std::vector<std::string>;

int Info(const Args& args);
int Convert(const Args& args);
int Check(const Args& args);
int Compare(const Args& args);

}  // namespace gestalt::tools
