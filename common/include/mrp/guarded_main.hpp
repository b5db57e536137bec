// The exit-code convention every mrp executable shares: 2 for bad input (one line on stderr),
// 3 for anything else that went wrong, otherwise what the body returns.
#pragma once

#include <exception>
#include <iostream>

#include "mrp/input_error.hpp"

namespace mrp {

template <class Body>
int guardedMain(Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace mrp
