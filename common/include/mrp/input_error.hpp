// Bad user input (files, scenario keys, CLI values): one line naming the file and the line or
// key, meant to be printed as-is before a non-zero exit.
#pragma once

#include <stdexcept>

namespace mrp {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mrp
