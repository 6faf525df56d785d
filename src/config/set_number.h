// set_number.h: the numbers of --set KEY=VALUE, read by TOML's rules — the one number parser of a
// config, whether a value comes from a file or from the command line.
#pragma once

#include <cstdint>
#include <string>

namespace hop {

enum class NumberRead { ok, not_a_number, out_of_range };

/// VALUE as the TOML line `v = VALUE` reads it (toml++): an integer (decimal, 0x, 0o, 0b,
/// underscores between digits) into `out`; a float or anything else is not_a_number, an integer
/// beyond 64 bits out_of_range.
NumberRead toml_integer(const std::string& value, std::int64_t& out);
/// The same for a float key: a TOML float (1.5, 1e-3, inf, nan) or integer; a hex float (0x1p-3) is
/// not TOML, so not_a_number.
NumberRead toml_float(const std::string& value, double& out);

}  // namespace hop
