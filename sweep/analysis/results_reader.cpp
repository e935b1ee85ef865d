#include "sweep/analysis/results_reader.h"

namespace sssp::sweep {

std::optional<StoredStudy> LoadStudy(ResultsStore& store, const std::string& name,
                                     std::string* error, const StudySelection& selection) {
  std::optional<StudyReader> reader = StudyReader::Open(store, name, selection, error);
  if (!reader) return std::nullopt;
  StoredStudy study;
  static_cast<StudyHeader&>(study) = reader->header();
  StoredCase c;
  while (reader->Next(c)) study.cases.push_back(c);
  return study;
}

}  // namespace sssp::sweep
