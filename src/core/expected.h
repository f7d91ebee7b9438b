// core: the result of an operation whose failure is an expected outcome at run time, not an error
// of the program nor of its input files: a sentence the grammar rejects, a fit without enough
// data, a demonstration that does not split. Holds a T or the reason there is none (the
// Expected<T> of BehaviorTree.CPP; Drake keeps exceptions for misuse). A caller that treats the
// failure as bad input turns it into an InputError with value_or_throw().
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include "core/error.h"

namespace cogil {

struct Unexpected {
  std::string reason;
};

template <class T>
class Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}  // NOLINT: implicit, as a return value
  Expected(Unexpected failure) : state_(std::move(failure)) {}  // NOLINT

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  // Misuse (a programming error, std::logic_error) when there is no value.
  const T& value() const& {
    if (!has_value()) throw std::logic_error("Expected has no value: " + error());
    return std::get<0>(state_);
  }
  T&& value() && {
    if (!has_value()) throw std::logic_error("Expected has no value: " + error());
    return std::get<0>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

  const std::string& error() const {
    static const std::string none;
    return has_value() ? none : std::get<1>(state_).reason;
  }
  // The value, or the reason as an InputError (bad input of the user's: exit status 2).
  T value_or_throw() && {
    if (!has_value()) throw InputError(error());
    return std::get<0>(std::move(state_));
  }

 private:
  std::variant<T, Unexpected> state_;
};

}  // namespace cogil
