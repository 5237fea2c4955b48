#include "JsonObjects.h"

#include "util/Error.h"

#include <cmath>
#include <cstdint>

namespace py = pybind11;

namespace passage::python {

py::object toPython(const nlohmann::json& value)
{
    using Type = nlohmann::json::value_t;
    switch (value.type()) {
    case Type::boolean:
        return py::bool_(value.get<bool>());
    case Type::number_integer:
        return py::int_(value.get<std::int64_t>());
    case Type::number_unsigned:
        return py::int_(value.get<std::uint64_t>());
    case Type::number_float: {
        const double d = value.get<double>();
        return std::isfinite(d) ? py::object(py::float_(d)) : py::object(py::none());
    }
    case Type::string:
        return py::str(value.get_ref<const std::string&>());
    case Type::array: {
        py::list list;
        for (const auto& item : value)
            list.append(toPython(item));
        return list;
    }
    case Type::object: {
        py::dict dict;
        for (const auto& [key, item] : value.items())
            dict[py::str(key)] = toPython(item);
        return dict;
    }
    default:
        return py::none();
    }
}

namespace {

std::string placeOf(const std::string& where, const std::string& path)
{
    return path.empty() ? where : where + ": " + path;
}

nlohmann::json integerToJson(py::handle value, const std::string& place)
{
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow == 0)
        return static_cast<std::int64_t>(i);
    const unsigned long long u = PyLong_AsUnsignedLongLong(value.ptr());
    if (overflow > 0 && !PyErr_Occurred())
        return static_cast<std::uint64_t>(u);
    PyErr_Clear();
    throw core::InputError(place + ": the integer " + py::str(value).cast<std::string>() +
                           " is out of range; expected one within 64 bits");
}

nlohmann::json toJsonAt(py::handle value, const std::string& where, const std::string& path, int depth)
{
    const std::string place = placeOf(where, path);
    if (depth > 64)
        throw core::InputError(place + ": nested deeper than 64 levels; expected a voyage document");
    if (value.is_none())
        return nullptr;
    if (py::isinstance<py::bool_>(value))
        return value.cast<bool>();
    if (py::isinstance<py::int_>(value))
        return integerToJson(value, place);
    if (py::isinstance<py::float_>(value))
        return value.cast<double>();
    if (py::isinstance<py::str>(value))
        return value.cast<std::string>();
    if (py::isinstance<py::dict>(value)) {
        nlohmann::json object = nlohmann::json::object();
        for (const auto& [key, item] : value.cast<py::dict>()) {
            if (!py::isinstance<py::str>(key))
                throw core::InputError(place + ": the key " + py::repr(key).cast<std::string>() +
                                       " is not a string; expected string keys as in JSON");
            const std::string name = key.cast<std::string>();
            object[name] = toJsonAt(item, where, path.empty() ? name : path + "." + name, depth + 1);
        }
        return object;
    }
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        nlohmann::json array = nlohmann::json::array();
        size_t i = 0;
        for (const auto& item : value)
            array.push_back(toJsonAt(item, where, path + "[" + std::to_string(i++) + "]", depth + 1));
        return array;
    }
    throw core::InputError(place + ": a " + std::string(Py_TYPE(value.ptr())->tp_name) +
                           " is not JSON; expected a dict, list, str, int, float, bool or None");
}

} // namespace

nlohmann::json toJson(py::handle value, const std::string& where)
{
    return toJsonAt(value, where, "", 0);
}

} // namespace passage::python
