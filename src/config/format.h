// format.h: how config values are spelled in TOML and in the docs (shared by the reader's
// messages and the writer).
#pragma once

#include <string>

#include "config/config.h"

namespace hop {

/// The type as the messages and docs name it ("number", "list of strings", ...).
const char* type_name(KeyType t);
/// The type with its article, for messages: "an integer", "a number", "a boolean", ...
std::string a_type_name(KeyType t);
/// A real as TOML writes it: shortest round-trip digits, always a float ("3.0", "1e-07").
std::string format_real(double v);
/// "[lo, hi]" of an Int, Real or RealOrAdaptive key.
std::string format_range(const KeyDef& k);
/// A TOML basic string with quotes, escapes and control characters as \uXXXX.
std::string quote(const std::string& s);

}  // namespace hop
