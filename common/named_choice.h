#pragma once
/// Enums whose values are chosen by name in an input file (a joint's "type", a contact's
/// "normal_law", ...). Each such enum E sits beside its spec struct with
/// `std::string toString(E)`, the one place its names are spelled; the readers here turn a
/// name into the value once, so model code switches on the enum and never compares text.
#include "common/json_input.h"

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// The one of `values` whose toString is `name`; nullopt when none is.
template <class E>
std::optional<E> findNamed(const std::string& name, std::initializer_list<E> values) {
    for (E v : values)
        if (toString(v) == name) return v;
    return std::nullopt;
}

/// The value named by the string at `key`, one of `values` (in the order the error message
/// lists them). @throws InputError as JsonObject::getChoice, with the same message.
template <class E>
E getNamedChoice(const JsonObject& o, const std::string& key, std::initializer_list<E> values) {
    std::vector<std::string> names;
    for (E v : values) names.push_back(toString(v));
    return *findNamed(o.getChoice(key, names), values);
}

/// The same, `defaultValue` when `key` is absent.
template <class E>
E getNamedChoice(const JsonObject& o, const std::string& key, std::initializer_list<E> values, E defaultValue) {
    return o.has(key) ? getNamedChoice(o, key, values) : defaultValue;
}

}  // namespace forkbench
