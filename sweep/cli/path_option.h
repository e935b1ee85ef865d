// A file option that must name a file: `--db ""` is a usage error (exit 1),
// not a path the file system or SQLite is left to interpret (SQLite opens a
// private temporary database for "", which no later command could read).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace sssp::cli {

inline CLI::Validator NonEmptyPath() {
  return CLI::Validator(
      [](const std::string& value) {
        return value.empty() ? std::string("an empty path names no file") : std::string();
      },
      "PATH", "non-empty path");
}

}  // namespace sssp::cli
