// foot.h: the foot designs — one enum and one table (letter, design, colours) that every layer reads.
//
// The letter is the foot's spelling everywhere outside the program: config (`batch.feet`, `[feet.A]`),
// `--foot`, the CSVs' `foot` column and the report's labels; input accepts either case. Each foot's
// bodies and outline are built from the model's table of builders (src/model/feet.cpp), indexed by
// the same enum. A new foot: a row here, a builder there (docs/architecture.md, "How to add").
#pragma once

#include <cctype>
#include <string>
#include <vector>

namespace hop {

/// A foot design.
enum class Foot : unsigned char { A, B, C };
inline constexpr int kFootCount = 3;

/// What the program knows of a foot besides its bodies.
struct FootInfo {
  Foot foot;
  char letter;         ///< its name in config, on the command line and in the CSVs
  const char* design;  ///< one line for docs and messages
  const char* colour;  ///< its colour in the report's charts
  const char* tint;    ///< a light shade of it, for fills
};

// colours: the Okabe-Ito palette (orange, blue, bluish green), readable with any colour vision
inline constexpr FootInfo kFeet[kFootCount] = {
    {Foot::A, 'A', "block on a sprung ankle", "#E69F00", "#FBE3B3"},
    {Foot::B, 'B', "round load-bearing heel and a sprung ground-angle probe", "#0072B2", "#BFD9EC"},
    {Foot::C, 'C', "sprung toe, rubbery heel, slippery toe, crest-sensing sole and a rope", "#009E73", "#B3E2D5"},
};

inline const FootInfo& foot_info(Foot f) { return kFeet[static_cast<int>(f)]; }
inline char foot_letter(Foot f) { return foot_info(f).letter; }
/// "A", "B" or "C".
inline std::string foot_name(Foot f) { return std::string(1, foot_letter(f)); }

/// The foot named s ("A" or "a", ...); false (and *out unchanged) when no foot is.
inline bool parse_foot(const std::string& s, Foot* out) {
  if (s.size() != 1) return false;
  const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  for (const FootInfo& f : kFeet)
    if (f.letter == c) return *out = f.foot, true;
  return false;
}

/// Every foot's name, in the table's order: {"A", "B", "C"}.
inline std::vector<std::string> foot_names() {
  std::vector<std::string> v;
  for (const FootInfo& f : kFeet) v.push_back(std::string(1, f.letter));
  return v;
}

}  // namespace hop
