// Enums generated from the name lists of fields.hpp: C++ compares and switches on the enum, and only the
// edge to Python (and the tests) spells a value by its name. Named<E> holds an E and converts from and to
// its name, so `spec.kind = "sine"` and `status == "ok"` read as before while the step compares numbers.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace neubot {

// Specialised by NEUBOT_ENUM: the names and docs of E's values, in declaration order, and what E is called.
template <class E>
struct EnumTraits;

#define NEUBOT_ENUMERATOR(name, doc) name,
#define NEUBOT_ENUM_NAME(name, doc) #name,
#define NEUBOT_ENUM_DOC(name, doc) doc,
// enum class E { each name of LIST... }, with its traits; `what` names it in messages ("controller kind").
#define NEUBOT_ENUM(E, LIST, what)                                        \
    enum class E { LIST(NEUBOT_ENUMERATOR) };                             \
    template <>                                                           \
    struct EnumTraits<E> {                                                \
        static constexpr const char* kWhat = what;                        \
        static constexpr const char* kNames[] = {LIST(NEUBOT_ENUM_NAME)}; \
        static constexpr const char* kDocs[] = {LIST(NEUBOT_ENUM_DOC)};   \
    };

template <class E>
constexpr std::size_t enum_count() {
    return std::size(EnumTraits<E>::kNames);
}

template <class E>
const char* enum_name(E e) {
    return EnumTraits<E>::kNames[static_cast<std::size_t>(e)];
}

// "a, b or c": E's names, for messages.
template <class E>
std::string enum_names() {
    std::string names;
    for (std::size_t k = 0; k < enum_count<E>(); ++k)
        names += std::string(k == 0 ? "" : k + 1 < enum_count<E>() ? ", " : " or ") + EnumTraits<E>::kNames[k];
    return names;
}

// A name that is none of E's is held as invalid, for check_spec to refuse naming the field (it would
// otherwise be an error with no struct or field to name, wherever the value was set).
template <class E>
class Named {
public:
    constexpr Named() : value_{} {}      // the first name
    constexpr Named(E e) : value_(e) {}  // implicit, as a plain enum member would be
    Named(std::string_view name) : value_(static_cast<E>(enum_count<E>())) {
        for (std::size_t k = 0; k < enum_count<E>(); ++k)
            if (name == EnumTraits<E>::kNames[k]) value_ = static_cast<E>(k);
    }
    Named(const char* name) : Named(std::string_view(name)) {}
    constexpr operator E() const { return value_; }
    bool valid() const { return static_cast<std::size_t>(value_) < enum_count<E>(); }
    const char* name() const { return valid() ? enum_name(value_) : "(unknown)"; }
    friend bool operator==(Named a, std::string_view b) { return b == a.name(); }
    friend bool operator!=(Named a, std::string_view b) { return !(a == b); }
    friend std::ostream& operator<<(std::ostream& os, Named a) { return os << a.name(); }

private:
    E value_;
};

}  // namespace neubot
