// The command line of the benchmark programs, read one option at a time.
#ifndef LCCH_PSB_COMMAND_LINE_H
#define LCCH_PSB_COMMAND_LINE_H

#include "psb/dataset.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

/// The arguments of a program, option by option:
///
///     psb::Arguments args(argc, argv);
///     while (args.next())
///       if (args.option() == "--out") out = args.value();
///       else if (args.option() == "--points") points = args.count();
///
/// Every error is a std::invalid_argument that names the option.
class Arguments {
 public:
  /// The arguments after the program's name.
  Arguments(int argc, char** argv) : m_args(argv + (argc > 0 ? 1 : 0), argv + (argc > 0 ? argc : 0)) {}
  explicit Arguments(std::vector<std::string> args) : m_args(std::move(args)) {}

  /// Moves to the next option; false when none is left.
  bool next() {
    if (m_next >= m_args.size()) return false;
    m_option = m_args[m_next++];
    return true;
  }
  /// The option `next()` moved to.
  const std::string& option() const { return m_option; }
  /// The argument after the option; throws "missing value after OPTION" at the end.
  std::string value() {
    if (m_next >= m_args.size()) throw std::invalid_argument("missing value after " + m_option);
    return m_args[m_next++];
  }
  /// The value as a non-negative integer (`parse_count_option()`).
  unsigned long long count() {
    const std::string v = value();
    return parse_count_option(m_option, v);
  }
  /// Whether an argument follows that is not an option (does not start with "--").
  bool value_follows() const { return m_next < m_args.size() && m_args[m_next].compare(0, 2, "--") != 0; }

 private:
  std::vector<std::string> m_args;
  std::size_t m_next = 0;
  std::string m_option;
};

}  // namespace psb

#endif  // LCCH_PSB_COMMAND_LINE_H
