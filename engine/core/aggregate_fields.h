#pragma once
/// aggregate_field_count<T>(): how many members an aggregate struct has, known at compile time.
///
/// It counts how many initialisers T{...} accepts, each a value that converts to any type (the
/// technique of boost::pfr). Exact for structs whose members are scalars or classes; an array
/// member would count as its elements (brace elision), so none of the counted structs has one.

#include <cstddef>

namespace sar {
namespace aggregate_detail {

/// Converts to anything; only ever named in unevaluated initialisers, so never defined.
struct AnyValue {
  /// The conversion to each member's type.
  template <class T>
  operator T() const;
};

}  // namespace aggregate_detail

/// The number of members of aggregate T (Given: the initialisers already known to fit).
template <class T, class... Given>
constexpr std::size_t aggregate_field_count() {
  using aggregate_detail::AnyValue;
  if constexpr (requires { T{Given{}..., AnyValue{}}; })
    return aggregate_field_count<T, Given..., AnyValue>();
  else
    return sizeof...(Given);
}

}  // namespace sar
