// The start-up floor of scripts/bench: a bare C++ program linked against the
// libraries sssp links, as sssp links them (libstdc++, oneTBB and SQLite,
// all shared), which prints one line naming the two libraries' versions and
// exits. What a process of
// sssp costs above this program's is sssp's own start-up; what this program
// costs is the dynamic loader's and the C++ runtime's, which no code of ours
// can remove while those libraries are shared (docs/performance.md).
#include <oneapi/tbb/version.h>
#include <sqlite3.h>

#include <iostream>

int main() {
  std::cout << "start-up floor: SQLite " << sqlite3_libversion() << ", oneTBB "
            << TBB_runtime_version() << "\n";
  return 0;
}
