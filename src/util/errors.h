// errors.h: the two failures the CLI turns into exit statuses.
#pragma once

#include <stdexcept>

namespace hop {

/// Bad usage or input found before anything is written: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// I/O or other failure at run time: exit status 3.
struct RuntimeFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hop
