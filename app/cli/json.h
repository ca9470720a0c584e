#pragma once
// The --json output of the commands, through nlohmann-json. Objects keep their keys in the
// order they were added (as ordered_json does), and a floating-point number is written as
// readers of this output expect: a whole one as an integer (a count of 100000 as 100000,
// not 100000.0 or 1e+05), a non-finite one as null, any other in the shortest form that
// reads back as the same double.

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace cli {
namespace json_detail {

// nlohmann's own conversions, except for floating-point numbers (above).
template <typename T, typename = void>
struct Serializer : nlohmann::adl_serializer<T> {};

template <typename T>
struct Serializer<T, std::enable_if_t<std::is_floating_point_v<T>>> {
    template <typename Json>
    static void to_json(Json& json, T value) {
        const double number = static_cast<double>(value);
        if (!std::isfinite(number))
            json = nullptr;
        else if (std::floor(number) == number && std::fabs(number) < 9.0e15)  // exact in int64
            json = static_cast<std::int64_t>(number);
        else
            nlohmann::adl_serializer<double>::to_json(json, number);
    }
    template <typename Json>
    static void from_json(const Json& json, T& value) {
        nlohmann::adl_serializer<T>::from_json(json, value);
    }
};

}  // namespace json_detail

// nlohmann::ordered_json with the number rule above.
using Json =
    nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t,
                         std::uint64_t, double, std::allocator, json_detail::Serializer>;

// `document` on one line and a newline, on stdout. Text that is not valid UTF-8 (a file
// name, say) is written with U+FFFD in place of the bad bytes rather than refused.
void printJson(const Json& document);

}  // namespace cli
