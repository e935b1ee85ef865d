#include "sweep/study/case_rows.h"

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
  tbb::parallel_for(std::int64_t{0}, n, [&](std::int64_t i) {
    StudyCase c = expansion_.At(start + i);
    CaseRow& row = (*piece)[static_cast<size_t>(i)];
    row.identity = std::move(c.identity);
    row.values = std::move(c.values);
    row.role = c.role;
    row.role_variable = c.role_variable;
    const nlohmann::ordered_json delta = InputDelta(c.input, study_.base);
    if (!delta.empty()) row.inputs = delta.dump();
  });
  for (const CaseRow& row : *piece) digester_.Add(row.identity);
  next_ = start + n;
  return true;
}

}  // namespace sssp::sweep
