#include "json_output.h"

#include <cmath>
#include <cstdint>

namespace fdp::cli {

Json jsonNumber(double value)
{
    // nlohmann writes every double with a fraction or an exponent ("0.0"); the tool has always written "0".
    constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
    if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < kExactIntegers &&
        !(value == 0.0 && std::signbit(value)))
        return static_cast<std::int64_t>(value);
    return value;
}

void writeJsonLine(const Json& document, std::ostream& out)
{
    out << document.dump(-1, ' ', false, Json::error_handler_t::replace) << '\n';
}

}  // namespace fdp::cli
