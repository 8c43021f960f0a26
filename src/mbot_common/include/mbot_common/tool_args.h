// The command-line parser of the offline tools: "--name value" options, "--name=value",
// flags and positional arguments; anything not consumed is an error. Core library: no ROS.
//
//   ToolArgs args(argc, argv);
//   const std::string bag = args.take("--bag");           // "" when absent
//   const double res = args.number("--resolution", 0.05);  // throws on "abc"
//   const bool quiet = args.flag("--quiet");
//   const auto files = args.positional();                  // throws on a leftover --option
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mbot_common {

/// A bad command line: the message says which argument and why.
class ArgError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ToolArgs {
 public:
  ToolArgs(int argc, char** argv);
  explicit ToolArgs(std::vector<std::string> args);

  /// True (and removed) when `name` is present.
  bool flag(const std::string& name);
  /// True when `name` is present (not removed).
  bool has(const std::string& name) const;
  /// Removes "name value" and returns the value; `def` when absent. Throws ArgError when the
  /// value is missing.
  std::string take(const std::string& name, const std::string& def = "");
  /// A number (the whole text must parse, finite or not); `def` when absent.
  double number(const std::string& name, double def);
  /// An integer; `def` when absent.
  int integer(const std::string& name, int def);
  /// `n` numbers after name (e.g. --init X Y THETA); empty when absent.
  std::vector<double> numbers(const std::string& name, size_t n);
  /// What is left; throws ArgError on a leftover "--option".
  std::vector<std::string> positional() const;
  /// Throws ArgError when anything was not consumed.
  void done() const;

  /// Parses a whole number text; throws ArgError naming `what`.
  static double parseNumber(const std::string& text, const std::string& what);

 private:
  long find(const std::string& name) const;
  std::vector<std::string> args_;
};

}  // namespace mbot_common
