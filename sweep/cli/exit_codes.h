// The exit codes of every sssp program (sssp, sssp-mpi), in one place. Scripts and CI
// rely on them; README §Exit codes lists the same table.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace sssp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;         ///< the command line is wrong
inline constexpr int kExitBadInput = 2;      ///< a deck, case, study or file is wrong (file:line:column)
inline constexpr int kExitNotConverged = 3;  ///< it ran, but some case did not converge
inline constexpr int kExitInterrupted =
    4;  ///< SIGINT/TERM/HUP/PIPE: stopped, what was done is kept
inline constexpr int kExitCheckFailed = 4;   ///< `sssp check`: an expectation does not hold
inline constexpr int kExitDatabase = 5;      ///< the results database cannot be used
inline constexpr int kExitInternalError = 6;  ///< out of memory, or a defect of sssp's own

/// What a code means, for --help.
inline std::string_view ExitCodeMeaning(int code) {
  switch (code) {
    case kExitOk: return "ok";
    case kExitUsage: return "usage error (the command line)";
    case kExitBadInput: return "bad input (the message names file, line, column and parameter)";
    case kExitNotConverged: return "ran, but some case did not converge (its reason is printed)";
    case kExitInterrupted:
      return "interrupted (SIGINT, SIGTERM, SIGHUP, a closed pipe), or an expectation does not "
             "hold";
    case kExitDatabase: return "results database problem";
    case kExitInternalError:
      return "out of memory, or an internal error (a defect: report it)";
    default: return "";
  }
}

/// A --help footer: an example command line and the exit codes it can give.
/// `codes` lists those beside 0 and 1 that the command can return; `code_four`
/// says what 4 means for this command when it is listed.
inline std::string HelpFooter(
    std::string_view example, std::initializer_list<int> codes,
    std::string_view code_four = "interrupted (SIGINT, SIGTERM, SIGHUP, a closed pipe)") {
  std::string text = "Example:\n  ";
  text += example;
  text += "\n\nExit codes:\n  0  ok\n  1  usage error (the command line)\n";
  for (int code : codes) {
    text += "  " + std::to_string(code) + "  ";
    text += code == kExitInterrupted ? code_four : ExitCodeMeaning(code);
    text += '\n';
  }
  return text;
}

}  // namespace sssp::cli
