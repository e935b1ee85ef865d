// The table of every input parameter of the manual (§4.2): its block, its
// subscripts and dimension limits, its compiled value, its input code number,
// its unit and who may set it. The NAMELIST reader, the JSON case format, the
// punch writer, the schema generator and the GIS control-variable lookup all
// read this one table, so a parameter is described once.
//
// Source of the rows: engine/model/parameters_data{1,2,3}.csv, parsed when
// the engine is built and compiled in (compiled_parameters.h). See
// docs/inputs.md for how each column was decided.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sssp::model {

/// `text` in upper case (ASCII): parameter and block names are matched so.
std::string UpperCase(std::string_view text);

/// The NAMELIST blocks of a deck (manual §4.1.4).
enum class Block {
  kData3,  ///< weight/volume data, read once per stage
  kData2,  ///< synthesis driver data
  kData1,  ///< GTSM trajectory data
};

std::string_view BlockName(Block block);  ///< "DATA3", "DATA2", "DATA1"

/// Who may set a parameter (or one element of it).
enum class Use {
  kUser,         ///< ordinary input
  kRequired,     ///< has no compiled value and must be input (IDVEL)
  kInternal,     ///< "not available to user": input is an error
  kUnused,       ///< read by the original but not used ("NOT USED", reserved)
  kOrbiterOnly,  ///< $DATA3 input that only the orbiter block uses
  kBoosterOnly,  ///< $DATA3 input that only the booster block uses
  kSynthesis,    ///< overwritten by the synthesis or the compiled ascent profile
};

std::string_view UseName(Use use);

/// Description of one element when it differs from its array's row
/// (e.g. C(103), the payload, inside the C(300) coefficient array). The
/// texts are the compiled tables' (compiled_parameters.h): they live as long
/// as the program.
struct ElementNote {
  int flat_index = 0;  ///< zero-based, Fortran (first index fastest) order
  Use use = Use::kUser;
  std::string_view unit;
  std::string_view description;
  bool operator==(const ElementNote& other) const = default;
};

/// The number of elements of an array of these extents (1: a scalar).
inline int ElementCount(std::span<const int> extents) {
  int count = 1;
  for (int extent : extents) count *= extent;
  return count;
}
/// Zero-based flat index of one-based subscripts in an array of these
/// extents, or nullopt when outside it.
std::optional<int> FlatIndexIn(std::span<const int> extents, std::span<const int> subscripts);

/// One parameter of the manual. A spec is a row of the tables compiled into
/// the program (compiled_parameters.h): every text and array is a view into
/// that constant data, so no text or value is copied when the program
/// starts, and a spec outlives any use of it.
struct ParameterSpec {
  Block block = Block::kData1;
  std::string_view name;                      ///< canonical acronym, upper case (e.g. "LNG")
  std::span<const std::string_view> aliases;  ///< other spellings the manual uses (e.g. "LONG")
  std::span<const int> extents;      ///< Fortran extents, first index first; empty = scalar
  std::string_view subscripts;       ///< the manual's letters, e.g. "K", "I,J,L"
  std::optional<int> code;           ///< $DATA1 input code number (GIS control variables)
  std::string_view internal;         ///< the original's internal slot, e.g. "V(5)", "Q(7,K)"
  std::span<const double> defaults;  ///< compiled value of every element
  std::string_view unit;             ///< manual unit (lb, ft, s, deg, n.mi., psf, psia ...)
  Use use = Use::kUser;
  std::string_view description;
  std::span<const ElementNote> element_notes;  ///< sorted by flat_index
  int offset = 0;  ///< first slot of this parameter in its block's storage

  /// The product of the extents (1 for a scalar). Inline: every read by
  /// name and every span of a parameter's values asks for it.
  int element_count() const { return ElementCount(extents); }
  int rank() const { return static_cast<int>(extents.size()); }
  bool is_scalar() const { return extents.empty(); }

  /// Zero-based flat index of one-based subscripts, or nullopt when outside
  /// the dimension. Scalars take an empty subscript list.
  std::optional<int> FlatIndex(std::span<const int> subscripts_one_based) const;
  /// One-based subscripts of a flat index.
  std::vector<int> Subscripts(int flat_index) const;
  /// "C(103)", "XM2(1,2)" or "LAT" for a scalar.
  std::string ElementName(int flat_index) const;
  /// "C(300)", "C2(25,12,5)", "LAT".
  std::string DeclaredName() const;

  /// The use and description that apply to one element.
  Use ElementUse(int flat_index) const;
  const ElementNote* Note(int flat_index) const;

  /// Field by field, the arrays element by element (values as bits).
  bool operator==(const ParameterSpec& other) const;
};

/// All parameters of the three blocks: the compiled specs (no text or value is
/// parsed or copied) and a name table of each block, made once; immutable,
/// safe to share between threads.
class ParameterRegistry {
 public:
  static const ParameterRegistry& Get();

  /// Look up a name or alias (case-insensitive) in one block.
  const ParameterSpec* Find(Block block, std::string_view name) const;
  /// Which other block knows this name, if any (for "wrong block" errors).
  std::optional<Block> BlockOf(std::string_view name) const;
  /// The known name (of this block) closest to a misspelling.
  std::string Nearest(Block block, std::string_view name) const;

  std::span<const ParameterSpec> Parameters(Block block) const;
  int StorageSize(Block block) const;

  /// The $DATA1 parameter with an input code number (GIS control variable).
  /// Section (K) and block (M) parameters share code numbers with scalars
  /// (manual §4.2.3.2): `section_parameter` picks the Q/VQ table.
  const ParameterSpec* FindByCode(int code, bool section_parameter) const;

  /// Points at the compiled specs and makes the name tables.
  ParameterRegistry();

 private:
  /// Names compare with their ASCII letters upper-cased (other bytes as they
  /// are), as NAMELIST reads them.
  struct CaseBlindHash {
    size_t operator()(std::string_view name) const;
  };
  struct CaseBlindEqual {
    bool operator()(std::string_view a, std::string_view b) const;
  };
  /// Every name and alias of one block: canonical names first and the first
  /// of equal names kept, so an alias never shadows a name. The keys view the
  /// compiled specs' texts, and a look-up by a std::string_view does not
  /// allocate: look-ups run in the flight's set-up for every trajectory.
  using NameTable =
      std::unordered_map<std::string_view, const ParameterSpec*, CaseBlindHash, CaseBlindEqual>;

  std::array<std::span<const ParameterSpec>, 3> blocks_;
  std::array<NameTable, 3> by_name_;
};

}  // namespace sssp::model
