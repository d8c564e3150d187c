#include "core/number_text.h"

#include <stdexcept>

namespace rotorad {

std::optional<double> parse_number_text(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {  // invalid_argument (no number) or out_of_range (overflow)
    return std::nullopt;
  }
}

}  // namespace rotorad
