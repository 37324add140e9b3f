#include "world/draw.hpp"

#include <cmath>
#include <stdexcept>

#include "world/number_text.hpp"

namespace foresight {
namespace {

std::string listed(const std::vector<double>& values, const char* open, const char* close) {
  std::string text = open;
  for (std::size_t i = 0; i < values.size(); ++i)
    text += (i ? ", " : "") + detail::number_text(values[i]);
  return text + close;
}

}  // namespace

double Draw::value() const {
  if (kind != Kind::fixed || values.size() != 1)
    throw std::logic_error("Draw::value(): " + describe() + " has not been drawn");
  return values.front();
}

double Draw::sample(SeededStream& stream) const {
  switch (kind) {
    case Kind::fixed:
      return value();
    case Kind::uniform:
      return values[0] + (values[1] - values[0]) * stream.uniform();
    case Kind::normal:
      return values[0] + values[1] * stream.normal();
    case Kind::choice:
      return values[stream.index(values.size())];
  }
  return value();
}

std::string Draw::problem() const {
  for (double v : values)
    if (!std::isfinite(v)) return describe() + ": every number must be finite";
  switch (kind) {
    case Kind::fixed:
      return values.size() == 1 ? "" : "a fixed value is one number";
    case Kind::uniform:
      if (values.size() != 2) return "uniform takes [low, high]";
      return values[0] <= values[1] ? "" : describe() + ": low must not exceed high";
    case Kind::normal:
      if (values.size() != 2) return "normal takes [mean, standard deviation]";
      return values[1] >= 0.0 ? "" : describe() + ": the standard deviation must be >= 0";
    case Kind::choice:
      return values.empty() ? "choice takes a non-empty list of values" : "";
  }
  return {};
}

std::string Draw::describe() const {
  switch (kind) {
    case Kind::fixed:
      return values.size() == 1 ? detail::number_text(values.front()) : listed(values, "[", "]");
    case Kind::uniform:
      return "uniform " + listed(values, "[", "]");
    case Kind::normal:
      return "normal " + listed(values, "(", ")");
    case Kind::choice:
      return "choice " + listed(values, "[", "]");
  }
  return {};
}

}  // namespace foresight
