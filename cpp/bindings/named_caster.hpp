// Named<E> (neubot/named.hpp) as a Python str: the edge where enums become their names. An unknown name
// is kept as invalid, and check_spec refuses it naming the field.
#pragma once

#include "neubot/named.hpp"

#include <pybind11/pybind11.h>

#include <string>

namespace pybind11::detail {

template <class E>
struct type_caster<neubot::Named<E>> {
    PYBIND11_TYPE_CASTER(neubot::Named<E>, const_name("str"));

    bool load(handle src, bool) {
        if (!isinstance<str>(src)) return false;
        value = neubot::Named<E>(src.cast<std::string>());
        return true;
    }
    static handle cast(neubot::Named<E> v, return_value_policy, handle) { return str(v.name()).release(); }
};

}  // namespace pybind11::detail
