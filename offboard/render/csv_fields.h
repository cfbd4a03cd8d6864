// offboard/render/csv_fields.h — the small CSV vocabulary of the renderer's
// readers: splitting a line on commas and parsing one number, strictly.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hrp2::render {

// Splits on ',' (no quoting: the project's logs never quote), trimming a
// trailing '\r'.
std::vector<std::string_view> splitCsv(std::string_view line);

// A whole field as a finite double; false on anything else.
bool parseNumber(std::string_view field, double& out);

}  // namespace hrp2::render
