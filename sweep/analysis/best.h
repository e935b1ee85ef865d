// Design by shopping (docs/decisions.md): the k best feasible designs of a
// study by one metric (`sssp best`), and the Pareto front of two metrics
// over its feasible designs (`sssp pareto`), each read in one pass over a
// StudyReader. A design is feasible when it converged and meets every
// constraint (constraint.h); a failed case is never feasible, and the counts
// say how many cases failed, converged and were feasible.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sweep/analysis/constraint.h"
#include "sweep/analysis/pareto.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

/// One design of a best list or a front.
struct RankedDesign {
  std::int64_t case_index = 0;
  std::string identity;
  CaseStatus status = CaseStatus::kConverged;
  std::vector<double> variables;   ///< one per DesignTable::variables (NaN: NULL)
  std::vector<double> objectives;  ///< one per DesignTable::objectives
  std::vector<double> margins;     ///< one per constraint (ConstraintMargin)
};

/// The counts over every case read.
struct FeasibilityCounts {
  std::int64_t cases = 0, converged = 0, failed = 0, pending = 0;
  std::int64_t feasible = 0;  ///< converged, every constraint met, every objective finite
};

struct DesignTable {
  std::string study;
  std::vector<std::string> variables;         ///< study order
  std::vector<std::string> objectives;        ///< the ranked metric(s)
  std::vector<Sense> senses;                  ///< one per objective
  std::vector<MetricConstraint> constraints;  ///< in the order given
  FeasibilityCounts counts;
  std::vector<RankedDesign> rows;  ///< best first (best), or along the front (pareto)
};

/// The `count` best feasible designs by `metric`: ascending for kMinimize,
/// descending for kMaximize, ties by case_index (SQL's ORDER BY metric,
/// case_index LIMIT count over the feasible converged rows). The reader
/// must read every variable, the metric and the constraints' metrics.
/// nullopt with *error when a metric is not read.
std::optional<DesignTable> FindBest(StudyReader& reader, const std::string& metric, Sense sense,
                                    const std::vector<MetricConstraint>& constraints, int count,
                                    std::string* error);

/// The non-dominated feasible designs of two metrics (ParetoFront), ordered
/// by the first metric from best to worst. Memory: the feasible designs'
/// variables and two metrics (a few tens of bytes a design).
std::optional<DesignTable> FindParetoFront(StudyReader& reader, const std::string& first,
                                           Sense first_sense, const std::string& second,
                                           Sense second_sense,
                                           const std::vector<MetricConstraint>& constraints,
                                           std::string* error);

/// The metrics a best or pareto reader must read: the objectives, then the
/// constraints' metrics, each once.
std::vector<std::string> DesignMetrics(const std::vector<std::string>& objectives,
                                       const std::vector<MetricConstraint>& constraints);

std::string FormatDesignTable(const DesignTable& table);
/// One record per design: case_index, the variables, status, the
/// objectives, then "margin <constraint>" per constraint.
std::string FormatDesignCsv(const DesignTable& table);
std::string FormatDesignJson(const DesignTable& table);

}  // namespace sssp::sweep
