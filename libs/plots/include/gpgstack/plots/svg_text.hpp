#pragma once
// Text inside SVG documents: escaped labels and short numbers.
#include <string>

namespace gpgstack::plots {

/// `text` with &, <, > and " escaped for SVG text and attribute values.
std::string svg_escape(const std::string& text);
/// The shortest decimal form of a tick value: 0, 2.5, 10, 0.002 (−0 as 0).
std::string tick_label(double value);
/// A coordinate with one decimal, as the pictures write them.
std::string svg_number(double value);

}  // namespace gpgstack::plots
