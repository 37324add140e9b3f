#include "config/config_error.hpp"

#include <utility>

namespace foresight {
namespace {

std::string join_formatted(const std::vector<Diagnostic>& diagnostics) {
  if (diagnostics.empty()) return "configuration error";
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics)
    text += (text.empty() ? "" : "\n") + format_diagnostic(diagnostic);
  return text;
}

}  // namespace

std::string format_diagnostic(const Diagnostic& diagnostic) {
  const SourceLocation& where = diagnostic.where;
  std::string place = where.file;
  if (where.line > 0) {
    place += (place.empty() ? "" : ":") + std::to_string(where.line);
    if (where.column > 0) place += ":" + std::to_string(where.column);
  }
  std::string text;
  if (!place.empty()) text += place + ": ";
  if (!where.key.empty()) text += where.key + ": ";
  return text + diagnostic.message;
}

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_formatted(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace foresight
