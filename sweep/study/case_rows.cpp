#include "sweep/study/case_rows.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "engine/input/json_case.h"
#include "sweep/identity/case_identity.h"

namespace sssp::sweep {

StudyRecord RecordOf(const Study& study) {
  StudyRecord r;
  r.name = study.name;
  r.definition = study.definition.dump();
  r.key = StudyKey(study);
  r.mode = synthesis::EvaluationModeName(study.mode);
  for (const Variable& v : study.variables) r.variables.push_back(v.name);
  r.base_input = input::CaseToJson(study.base).dump();
  r.base_identity = CaseIdentity(study.base);
  r.warm_start = WarmStartModeName(study.warm_start);
  return r;
}

CaseRows::CaseRows(const Study& study, const Expansion& expansion)
    : study_(study), expansion_(expansion), digester_(study) {}

bool CaseRows::Next(std::vector<CaseRow>* piece) {
  const std::int64_t start = next_;
  const std::int64_t n = std::min(kPiece, expansion_.size() - start);
  piece->clear();
  if (n <= 0) return false;
  piece->resize(static_cast<size_t>(n));
  // Each thread resolves its placements into one input and writes their
  // deltas into one text, both kept from row to row (Expansion::At would
  // make a case a row): a row allocates its own strings and values only.
  struct Workspace {
    model::CaseInput input;
    std::string inputs;
  };
  tbb::enumerable_thread_specific<Workspace> workspaces;
  tbb::parallel_for(std::int64_t{0}, n, [&](std::int64_t i) {
    Workspace& work = workspaces.local();
    CasePlacement placement = expansion_.Place(start + i);
    PlaceInput(study_, placement, &work.input);
    CaseRow& row = (*piece)[static_cast<size_t>(i)];
    row.identity = expansion_.Identify(work.input);
    row.values = std::move(placement.values);
    row.role = placement.role;
    row.role_variable = placement.role_variable;
    WriteInputDelta(work.input, study_.base, &work.inputs);
    row.inputs = work.inputs;
  });
  for (const CaseRow& row : *piece) digester_.Add(row.identity);
  next_ = start + n;
  return true;
}

}  // namespace sssp::sweep
