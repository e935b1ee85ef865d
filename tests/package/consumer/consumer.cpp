// A program of someone else's, built against the installed package and
// including only <sssp/...>: synthesizes every case of a deck with the engine
// and prints, per case, its identity (sweep) and liftoff weight; then runs a
// study into a results store with two threads and reads its cases back.
// Exits 1 when the engine's version is not the installed package's or a case
// does not converge.
#include <sssp/sssp.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: sssp_consumer DECK STUDY DB\n");
    return 1;
  }
  const sssp::BuildInfo& build = sssp::GetBuildInfo();
  if (build.version != SSSP_PACKAGE_VERSION) {
    std::fprintf(stderr, "engine %s, package %s\n", std::string(build.version).c_str(),
                 SSSP_PACKAGE_VERSION);
    return 1;
  }
  int exit_code = 0;
  std::vector<sssp::input::Diagnostic> warnings;
  for (const auto& c : sssp::input::ReadCasesFile(argv[1], &warnings)) {
    const auto result = sssp::synthesis::Synthesize(c, sssp::synthesis::SynthesisBudget{});
    std::printf("%s glow_lb=%.1f %s\n", sssp::sweep::CaseIdentity(c).c_str(), result.glow_lb,
                result.succeeded() ? "converged" : "failed");
    if (!result.succeeded()) exit_code = 1;
  }

  // A study into a store (oneTBB and SQLite come linked, never included).
  const sssp::sweep::Study study = sssp::sweep::ReadStudyFile(argv[2]);
  sssp::sweep::ResultsStore store(argv[3]);
  sssp::sweep::RegisterOptions registration;
  registration.engine_version = std::string(build.version);
  sssp::sweep::RunOptions run;
  run.threads = 2;
  run.mode = study.mode;
  run.budget = study.budget;
  const auto outcome = sssp::sweep::RunStudyInStore(study, store, registration, run);
  std::string error;
  const auto stored = sssp::sweep::LoadStudy(store, study.name, &error);
  if (!outcome.complete || !stored) {
    std::fprintf(stderr, "study %s: %s\n", study.name.c_str(), error.c_str());
    return 1;
  }
  int stored_converged = 0;
  for (const auto& c : stored->cases) stored_converged += c.converged() ? 1 : 0;
  std::printf("study %s: %d of %zu stored cases converged\n", study.name.c_str(), stored_converged,
              stored->cases.size());
  return exit_code;
}
