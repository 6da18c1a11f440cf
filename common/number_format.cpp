#include "common/number_format.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace forkbench {

std::string formatNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buf[40];
    const auto result = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, result.ptr);
}

std::string formatSignificant(double value, int significant) {
    std::ostringstream s;
    s.precision(significant);
    s << value;
    return s.str();
}

std::string formatFixed(double value, int decimals) {
    std::ostringstream s;
    s << std::fixed;
    s.precision(decimals);
    s << value;
    return s.str();
}

}  // namespace forkbench
