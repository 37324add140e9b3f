// ViewError: an input `foresight view` cannot use (a run directory without a run log, a run log
// that is not one, a bench folder that holds no such run), with a message that names the file
// (and line) or the option and says what is wrong. The program reports it and exits with 3.
#pragma once

#include <stdexcept>

namespace foresight {

class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foresight
