#pragma once
// The one error type of the probebake runtime. Its message is one line that names the file and the
// problem: "cannot read 'room.json': sets[0].counts: 3 numbers expected".
#include <stdexcept>
#include <string>

namespace probebake::runtime {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace probebake::runtime
