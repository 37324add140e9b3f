// ConfigError: everything wrong with a pipeline file, each problem with its place.
//
// Every diagnostic names the file, the line and column, the key (as a path such as
// agents[0].predictor) and what is allowed there. what() lists them all, one per line, in the
// compiler-like form "file:line:column: key: message".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace foresight {

struct SourceLocation {
  std::string file;
  int line = 0;     ///< 1-based; 0 when unknown
  int column = 0;   ///< 1-based; 0 when unknown
  std::string key;  ///< path of the key, e.g. "agents[0].predictor"; empty for the whole file
};

struct Diagnostic {
  SourceLocation where;
  std::string message;
};

std::string format_diagnostic(const Diagnostic& diagnostic);

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace foresight
