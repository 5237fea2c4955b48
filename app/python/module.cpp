// passage._passage: the C++ half of the Python package passage (see
// passage/__init__.py for the interface users call).
#include "Bindings.h"

#include "JsonObjects.h"

#include "util/Error.h"
#include "voyage/Voyage.h"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace passage::python;

namespace {

VoyageSource sourceOf(py::object voyage, std::string preset, std::vector<std::string> strategies,
                      std::vector<std::string> settings, std::string baseDirectory, std::string where)
{
    return VoyageSource{std::move(voyage), std::move(preset), std::move(strategies), std::move(settings),
                        std::move(baseDirectory), std::move(where)};
}

#define PASSAGE_VOYAGE_ARGS                                                                                        \
    py::arg("voyage"), py::arg("preset"), py::arg("strategies"), py::arg("settings"), py::arg("base_dir"),         \
        py::arg("where")

void bindPlanning(py::module_& m)
{
    m.def(
        "plan",
        [](py::object voyage, std::string preset, std::vector<std::string> strategies,
           std::vector<std::string> settings, std::string baseDir, std::string where) {
            return plan(sourceOf(voyage, preset, strategies, settings, baseDir, where));
        },
        PASSAGE_VOYAGE_ARGS);
    m.def(
        "evaluate",
        [](py::object route, py::object voyage, std::string preset, std::vector<std::string> strategies,
           std::vector<std::string> settings, std::string baseDir, std::string where, std::string strategy,
           double rpm, double speed_kn) {
            return evaluate(route, sourceOf(voyage, preset, strategies, settings, baseDir, where),
                            EvaluateOptions{strategy, rpm, speed_kn});
        },
        py::arg("route"), PASSAGE_VOYAGE_ARGS, py::arg("strategy"), py::arg("rpm"), py::arg("speed_kn"));
    py::class_<Passage>(m, "Passage")
        .def(py::init([](py::object voyage, std::string preset, std::vector<std::string> strategies,
                         std::vector<std::string> settings, std::string baseDir, std::string where) {
                 return Passage(sourceOf(voyage, preset, strategies, settings, baseDir, where));
             }),
             PASSAGE_VOYAGE_ARGS)
        .def("solve", &Passage::solve, py::arg("strategies"), py::arg("time_limit_h"))
        .def("with_departure", &Passage::withDeparture, py::arg("iso"))
        .def_property_readonly("voyage", &Passage::voyage);
}

} // namespace

PYBIND11_MODULE(_passage, m)
{
    m.doc() = "passage's planner (C++); use the package passage";
    py::register_exception<passage::core::InputError>(m, "InputError", PyExc_ValueError);
    bindPlanning(m);
    bindBatch(m);
    m.def("preset", [](const std::string& name) { return toPython(passage::core::voyagePresetJson(name)); },
          py::arg("name"));
}
