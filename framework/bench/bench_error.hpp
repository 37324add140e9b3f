// BenchError: a bench cannot go on for a reason the user can fix: its results directory holds
// another bench, shards to merge do not belong together, a journal names a run outside the bench,
// a file cannot be written. The message says which file or run, and what to do.
#pragma once

#include <stdexcept>

namespace foresight {

class BenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foresight
