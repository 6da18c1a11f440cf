#pragma once
/// Number-to-text rules of forkbench's text outputs (CSV cells, history rows, evidence and
/// progress lines). JSON numbers are written by nlohmann::json.
#include <string>

namespace forkbench {

/// Shortest decimal text that reads back to the same double (std::to_chars); "nan", "inf"
/// and "-inf" for the non-finite values. Deterministic across runs and platforms.
std::string formatNumber(double value);

/// `significant` significant digits in the shortest of fixed and exponent notation (the
/// iostream default "%g" rule), e.g. formatSignificant(0.012345, 3) == "0.0123".
std::string formatSignificant(double value, int significant);

/// `decimals` digits after the point (iostream's std::fixed, "%.*f"), e.g.
/// formatFixed(9.8765, 2) == "9.88"; "-0.00", "nan" and "inf" as iostream writes them.
std::string formatFixed(double value, int decimals);

}  // namespace forkbench
