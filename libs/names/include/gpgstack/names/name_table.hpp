#pragma once
// One table per enum that is read from or written to text (config files, command
// lines, logs): the same entries give both directions, as Ceres pairs XToString
// with StringToX, so a name can never be spelled one way when written and another
// when read.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace gpgstack::names {

template <class Enum, std::size_t N>
struct NameTable {
  std::array<std::pair<Enum, std::string_view>, N> entries;

  /// The name of `value`; "invalid" for a value outside the table (a cast integer).
  constexpr std::string_view name(Enum value) const {
    for (const auto& [v, n] : entries)
      if (v == value) return n;
    return "invalid";
  }

  /// The value named `text`, or nothing when no entry has that name.
  constexpr std::optional<Enum> parse(std::string_view text) const {
    for (const auto& [v, n] : entries)
      if (n == text) return v;
    return std::nullopt;
  }

  /// "a, b or c": for error messages that say what was expected.
  std::string alternatives() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) out += (i + 1 == N) ? " or " : ", ";
      out += entries[i].second;
    }
    return out;
  }
};

template <class Enum, class... Entries>
NameTable(std::pair<Enum, std::string_view>, Entries...) -> NameTable<Enum, 1 + sizeof...(Entries)>;

}  // namespace gpgstack::names
