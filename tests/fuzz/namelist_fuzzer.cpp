// libFuzzer target: the deck reader (IOS card, TITLES, NAMELIST blocks,
// multi-case carry-over) and the JSON case reader must never crash, hang or
// leak on any input; malformed input ends in InputError only.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sssp::input::Deck deck = sssp::input::ReadDeck(text, "fuzz.deck");
    // What was read must punch and read back.
    sssp::input::ReadDeck(sssp::input::WriteDeck(deck.cases), "punched.deck");
  } catch (const sssp::input::InputError&) {
  }
  try {
    sssp::input::ReadJsonCases(text, "fuzz.json");
  } catch (const sssp::input::InputError&) {
  }
  return 0;
}
