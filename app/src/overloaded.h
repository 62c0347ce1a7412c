// The visitor of several lambdas for std::visit over the panel's commands.
#pragma once

namespace speechface::app {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace speechface::app
