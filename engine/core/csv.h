#pragma once
/// CSV fields as RFC 4180 writes them, for every CSV the program writes.

#include <string>
#include <string_view>

namespace sar {

/// field as one CSV field: unchanged unless it holds a comma, a double quote, a carriage return
/// or a line feed; then in double quotes, each double quote doubled (line breaks kept inside).
std::string csv_field(std::string_view field);

}  // namespace sar
