// Numbers in messages, written as a person writes them: whole numbers as
// integers, others in as few digits as tell them apart from their neighbours
// ("1e+300", not 300 digits; "1048577", not "1.04858e+06", next to 1048576).
#pragma once

#include <string>

namespace lantern {

// The shortest "%g" text that reads back as `v` (as a float when `v` is one:
// 0.1f prints "0.1", not "0.100000001"), at least 6 significant digits
// unless fewer are exact. NaN and infinities print as "nan", "inf", "-inf".
std::string number_text(double v);

}  // namespace lantern
