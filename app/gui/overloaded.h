#pragma once
/// Overloaded: a visitor built from lambdas, for std::visit over Command.

namespace sar::gui {

/// Inherits the call operators of every lambda it is made from.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace sar::gui
