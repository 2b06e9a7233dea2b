#include "number_text.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace dsdsa {
namespace {

std::string digits(double value, int precision) {
  char buf[64];
  const auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, precision);
  if (ec != std::errc()) throw std::logic_error("numberText: buffer too small");
  return std::string(buf, end);
}

}  // namespace

std::string numberText(double value) {
  if (std::isnan(value)) return "nan";  // to_chars writes "-nan" for a negative one
  return digits(value == 0.0 ? 0.0 : value, 12);
}

std::string exactNumberText(double value) { return digits(value, 17); }

}  // namespace dsdsa
