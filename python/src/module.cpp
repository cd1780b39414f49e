// surgery_planner: the planner's modules for Python (numpy in, numpy and dicts out), for batch
// studies. Each function runs the module's own logic in this process, the way planner-cli runs
// it (docs/PYTHON.md says why not through the plugin ABI); the solves run with the GIL released.
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "arrays.h"
#include "compare_run.h"
#include "errors.h"
#include "fat_grafting_run.h"
#include "keyword_flags.h"
#include "mm_frame.h"
#include "model_files.h"
#include "planner/io/provenance.h"

namespace py = pybind11;
using namespace planner;
using namespace planner::python;

namespace {

// Ctrl-C during a run: polled by the waits, which run without the GIL.
bool pythonInterrupted() {
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
}

// `run()` with the GIL released; Ctrl-C during it (pythonInterrupted) raises KeyboardInterrupt.
template <class Run>
auto withoutGil(const Run& run) -> decltype(run()) {
    try {
        py::gil_scoped_release release;
        return run();
    } catch (const Interrupted&) {
        throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals raised
    }
}

py::object fromJson(const Json& value) { return py::module_::import("json").attr("loads")(value.dump()); }

void warnAll(const std::vector<std::string>& warnings, PyObject* category = PyExc_UserWarning) {
    for (const auto& w : warnings)
        if (PyErr_WarnEx(category, w.c_str(), 2) != 0) throw py::error_already_set();
}

std::string pathOf(py::handle path) { return py::str(py::module_::import("os").attr("fspath")(path)); }

bool isPath(py::handle value) {
    return PyUnicode_Check(value.ptr()) || py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

// report.json's inputs entry of a mesh given as arrays: what it was and a hash to trace it.
Json arrayInput(const Vertices& mm, const Triangles& F) {
    std::string bytes(reinterpret_cast<const char*>(mm.data()), static_cast<std::size_t>(mm.size()) * sizeof(double));
    bytes.append(reinterpret_cast<const char*>(F.data()), static_cast<std::size_t>(F.size()) * sizeof(int));
    return Json{{"source", "array"}, {"unit", "mm"}, {"vertex_count", mm.rows()}, {"triangle_count", F.rows()},
                {"sha256", io::sha256Hex(bytes.data(), bytes.size())}};
}

struct MeshArrays {
    Vertices mm;
    TriMesh dm;
};

MeshArrays meshFrom(py::handle V, py::handle F, const char* vName, const char* fName) {
    MeshArrays m;
    m.mm = verticesFrom(V, vName);
    m.dm.F = trianglesFrom(F, fName, m.mm.rows());
    m.dm.V = dmFromMm(m.mm);
    return m;
}

py::object resultTuple(const char* type, py::object V, py::object F, py::object perVertex, py::object report) {
    return py::module_::import("surgery_planner").attr(type)(V, F, perVertex, report);
}

void warnIfNotConverged(const Json& report, const char* what) {
    if (report.value("converged", true)) return;
    const std::string message = std::string(what) + " did not converge (" + report.value("status", std::string("?")) +
                                (report.contains("message") ? "; " + report.value("message", std::string()) : "") +
                                "): the result is returned, marked \"converged\": false in its report";
    warnAll({message}, PyExc_RuntimeWarning);
}

py::tuple loadModel(py::handle path, const std::string& units, py::handle scale) {
    const std::string file = pathOf(path);
    const std::string scaleText = flagText(scale, "scale", false, "load_model");
    const LoadedModel model = withoutGil([&] { return loadModelMm(file, units, scaleText); });
    warnAll(model.warnings);
    return py::make_tuple(numpyFrom(model.mesh.V), numpyFrom(model.mesh.F));
}

py::object loadMarkers(py::handle path, py::object markup) {
    const std::string file = pathOf(path);
    const std::string choice = markup.is_none() ? std::string() : std::string(py::str(markup));
    LoadedMarkers markers = loadMarkersMm(file, choice);
    warnAll(markers.notes);
    Vertices rows(static_cast<Eigen::Index>(markers.pointsMm.size()), 3);
    for (std::size_t i = 0; i < markers.pointsMm.size(); ++i) rows.row(static_cast<Eigen::Index>(i)) = markers.pointsMm[i].transpose();
    return numpyFrom(rows);
}

py::object fatGrafting(py::handle V, py::handle F, py::handle markers, py::handle volumeCm3, py::object markup,
                       const py::kwargs& parameters) {
    const auto& table = fatGraftingFlags();
    FatGraftingRun run;
    run.flags = flagsFromKeywords(parameters, table, "fat_grafting");
    run.flags["volume-cm3"] = flagText(volumeCm3, "volume_cm3", false, "fat_grafting");
    const MeshArrays mesh = meshFrom(V, F, "V", "F");
    run.meshDm = mesh.dm;
    run.modelInput = arrayInput(mesh.mm, mesh.dm.F);
    if (isPath(markers)) {
        run.markersPath = pathOf(markers);
        if (!markup.is_none()) run.markup = py::str(markup);
    } else {
        if (!markup.is_none()) throw py::type_error("fat_grafting(): markup= chooses a markup of a markers file; the markers given are an array");
        run.markersMm = pointsFrom(markers, "markers");
    }
    const FatGraftingOutcome out = withoutGil([&] { return runFatGrafting(run, pythonInterrupted); });
    warnAll(out.warnings);
    warnIfNotConverged(out.report, "the simulation");
    return resultTuple("FatGraftingResult", numpyFrom(mmFromDm(out.meshDm.V, mesh.dm.V, mesh.mm)), numpyFrom(out.meshDm.F),
                       numpyFrom(out.signedDisplacementMm), fromJson(out.report));
}

py::object compare(py::handle Va, py::handle Fa, py::object Vb, py::object Fb, py::object markers, py::object landmarksA,
                   py::object landmarksB, const py::kwargs& parameters) {
    CompareRun run;
    run.flags = flagsFromKeywords(parameters, compareFlags(), "compare");
    const MeshArrays a = meshFrom(Va, Fa, "V_a", "F_a");
    run.aDm = a.dm;
    run.aInput = arrayInput(a.mm, a.dm.F);
    if (Vb.is_none() != Fb.is_none()) throw py::type_error("compare(): give both V_b and F_b, or neither (A against its mirror image)");
    MeshArrays b;
    if (!Vb.is_none()) {
        b = meshFrom(Vb, Fb, "V_b", "F_b");
        run.bDm = b.dm;
        run.bInput = arrayInput(b.mm, b.dm.F);
    }
    if (!markers.is_none()) run.outlineMm = pointsFrom(markers, "markers");
    if (!landmarksA.is_none()) run.landmarksAMm = pointsFrom(landmarksA, "landmarks_a");
    if (!landmarksB.is_none()) run.landmarksBMm = pointsFrom(landmarksB, "landmarks_b");
    const CompareOutcome out = withoutGil([&] { return runCompare(run, pythonInterrupted); });
    warnAll(out.warnings);
    warnIfNotConverged(out.report, "the alignment");
    const Vertices& inputDm = b.dm.V.rows() ? b.dm.V : a.dm.V;
    const Vertices& inputMm = b.dm.V.rows() ? b.mm : a.mm;
    return resultTuple("CompareResult", numpyFrom(mmFromDm(out.meshDm.V, inputDm, inputMm)), numpyFrom(out.meshDm.F),
                       numpyFrom(out.distanceMm), fromJson(out.report));
}

}  // namespace

PYBIND11_MODULE(surgery_planner, m) {
    m.doc() = "The surgery planner's modules on numpy arrays: load_model, load_markers, fat_grafting, compare "
              "(docs/PYTHON.md). Lengths in mm, volumes in cm3; V is #V x 3 float64, F #F x 3 integer.";
    m.attr("__version__") = io::plannerVersion();
    static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            inputError(e.what());
        } catch (const std::invalid_argument& e) {
            inputError(e.what());
        }
    });
    const py::object namedtuple = py::module_::import("collections").attr("namedtuple");
    m.attr("FatGraftingResult") = namedtuple("FatGraftingResult", "V F displacement_mm report");
    m.attr("CompareResult") = namedtuple("CompareResult", "V F distance_mm report");
    m.attr("FatGraftingResult").attr("__module__") = "surgery_planner";
    m.attr("CompareResult").attr("__module__") = "surgery_planner";

    m.def("load_model", &loadModel, py::arg("path"), py::arg("units") = "dm", py::arg("scale") = 1.0,
          "(V, F) of a mesh file as planner-cli --model/--units/--scale reads it: V #V x 3 float64 in mm (the file's\n"
          "coordinates x units x scale; a file in RAS turned into LPS, the frame markups are read in), F #F x 3 int32.");
    m.def("load_markers", &loadMarkers, py::arg("path"), py::arg("markup") = py::none(),
          "#M x 3 float64, mm: the control points of a 3D Slicer .mrk.json as planner-cli --markers/--markup reads them.");
    m.def("fat_grafting", &fatGrafting, py::arg("V"), py::arg("F"), py::arg("markers"), py::arg("volume_cm3"), py::kw_only(),
          py::arg("markup") = py::none(),
          "Simulates a fat graft (volume_cm3 > 0) or liposuction (< 0) in the region outlined by `markers` (#M x 3 mm,\n"
          "or a .mrk.json path) on the mesh V (mm), F. Keyword arguments: the parameters of planner-cli run fat-grafting,\n"
          "named as its flags with '_' for '-' (see fat_grafting_parameters()). Returns FatGraftingResult(V, F,\n"
          "displacement_mm, report): the result mesh (the region refined: more vertices), the signed displacement per\n"
          "vertex (mm, + outward) and the report as report.json has it. Raises InputError (a ValueError) with the\n"
          "CLI's message for anything the CLI refuses.");
    m.def("compare", &compare, py::arg("V_a"), py::arg("F_a"), py::arg("V_b") = py::none(), py::arg("F_b") = py::none(),
          py::kw_only(), py::arg("markers") = py::none(), py::arg("landmarks_a") = py::none(),
          py::arg("landmarks_b") = py::none(),
          "Aligns B onto A (or, without B, A onto its own mirror image) and measures the signed distance and the volume\n"
          "between them, inside the outline `markers` if given. Keyword arguments: the parameters of planner-cli run\n"
          "compare (see compare_parameters()). Returns CompareResult(V, F, distance_mm, report): B aligned (mm), the\n"
          "signed distance of each of its vertices to A (mm, > 0 outside A) and the report as report.json has it.");
    m.def("fat_grafting_parameters", [] { return fromJson(keywordTable(fatGraftingFlags())); },
          "The keyword parameters of fat_grafting: name, flag, unit, min, max, choices, default, help.");
    m.def("compare_parameters", [] { return fromJson(keywordTable(compareFlags())); },
          "The keyword parameters of compare: name, flag, unit, min, max, choices, default, help.");
}
