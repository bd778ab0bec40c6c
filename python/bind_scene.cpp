// Bindings of kernel/scene (Scene, Shape adapters) and render/scene_render.h (a scene for a view).
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "python/common.h"
#include "python/render_options.h"
#include "io/render_file.h"
#include "kernel/scene/scene.h"
#include "render/framing.h"
#include "render/scene_render.h"

namespace gestalt::python {

void BindScene(py::module_& m) {
  // Shapes are shared and immutable; pybind11 holds them as shared_ptr<Shape> (no const holders).
  py::class_<Shape, std::shared_ptr<Shape>>(m, "Shape",
      "What a geometry node holds: a bounding box and tessellate(tolerance). Made by mesh_shape,\n"
      "sphere_shape, cylinder_shape, cone_shape, torus_shape; one shape may be added many times.")
      .def_property_readonly("bounds", &Shape::Bounds, "Bounds in the shape's own frame (a BBox).")
      .def("tessellate", &Shape::Tessellate, py::arg("tolerance"), "Triangles within tolerance.chordal (a Tessellated).")
      .def("__repr__", [](const Shape& s) { return "<gestalt.Shape " + s.Describe() + ">"; });
  auto hold = [](ShapePtr p) { return std::const_pointer_cast<Shape>(p); };
  m.def("mesh_shape", [=](const Mesh& mesh) { return hold(MeshShape(Checked(mesh, "mesh_shape"))); }, py::arg("mesh"),
        "A fixed mesh as a shape (tessellate returns a copy).");
  m.def("sphere_shape", [=](double r) { return hold(SphereShape(r)); }, py::arg("r"), "Sphere of radius r about the origin.");
  m.def("cylinder_shape", [=](double r, double h, bool c) { return hold(CylinderShape(r, h, c)); }, py::arg("r"),
        py::arg("h"), py::arg("center") = false, "Cylinder along +z (centred on the origin with center=True).");
  m.def("cone_shape", [=](double r1, double r2, double h, bool c) { return hold(ConeShape(r1, r2, h, c)); },
        py::arg("r1"), py::arg("r2"), py::arg("h"), py::arg("center") = false, "Cone frustum along +z.");
  m.def("torus_shape", [=](double major, double minor) { return hold(TorusShape(major, minor)); }, py::arg("major"),
        py::arg("minor"), "Torus about the z axis.");

  py::class_<Scene>(m, "Scene",
      "A scene graph: geometry nodes under transform nodes; node 0 (Scene.ROOT) is the root. Nothing\n"
      "is tessellated until a view asks (tessellate_for_view, render_scene).")
      .def(py::init<>())
      .def_readonly_static("ROOT", &Scene::kRoot)
      .def("add_transform", &Scene::AddTransform, py::arg("parent"), py::arg("parent_from_node"), py::arg("name") = "",
           "A transform node under parent; returns its id.")
      .def("add_geometry",
           [](Scene& s, Scene::NodeId parent, std::shared_ptr<Shape> shape, std::string name) {
             return s.AddGeometry(parent, std::move(shape), std::move(name));
           },
           py::arg("parent"), py::arg("shape"), py::arg("name") = "", "A geometry node under parent; returns its id.")
      .def("add",
           [](Scene& s, std::shared_ptr<Shape> shape, const Transform& t, std::string name, Scene::NodeId parent) {
             return s.Add(std::move(shape), t, std::move(name), parent);
           },
           py::arg("shape"), py::arg("transform") = Transform(), py::arg("name") = "", py::arg("parent") = Scene::kRoot,
           "shape placed by transform (e.g. a TransformStack's top) under parent; returns the geometry node.")
      .def_property_readonly("node_count", &Scene::NodeCount, "Nodes of the scene (transform and geometry).")
      .def_property_readonly("geometry_count", &Scene::GeometryCount, "Geometry nodes of the scene.")
      .def_property_readonly("bounds", &Scene::Bounds, "World bounds of all shapes (from their boxes, untessellated).")
      .def(
          "instances",
          [](const Scene& s) {
            std::vector<std::pair<std::string, Transform>> out;
            for (const ShapeInstance& i : s.Instances()) out.emplace_back(i.name, i.worldFromShape);
            return out;
          },
          "Every geometry node as (name, world_from_shape), depth first in insertion order: the product of\n"
          "the transforms on its path, root first (lecture 4.3, remark 4.5).");

  py::class_<SceneMeshes>(m, "SceneMeshes", "What a view needed of a scene: world meshes and per-node statistics.")
      .def_readonly("meshes", &SceneMeshes::meshes, "World-space meshes, one per visible node (copies).")
      .def_readonly("names", &SceneMeshes::names, "One name per mesh (the node names).")
      .def_readonly("tessellations", &SceneMeshes::tessellations, "Shape tessellations made.")
      .def_property_readonly("nodes", [](const SceneMeshes& s) {
        py::list out;
        for (const NodeViewStats& n : s.nodes) {
          py::dict d;
          d["node"] = n.node;
          d["name"] = n.name;
          d["culled"] = n.culled;
          d["floored"] = n.floored;
          d["tolerance"] = n.tolerance;
          d["world_error"] = n.worldError;
          d["triangles"] = n.triangles;
          out.append(d);
        }
        return out;
      }, "A dict per geometry node, with the keys node, name, culled, floored, tolerance (local), world_error\n"
         "and triangles.");

  m.def("tessellate_for_view",
        [](const Scene& scene, const Camera& camera, double pixels, double minRelativeChordal) {
          SceneViewOptions o;
          o.pixels = pixels;
          o.minRelativeChordal = minRelativeChordal;
          py::gil_scoped_release release;
          return TessellateForView(scene, camera, o);
        },
        py::arg("scene"), py::arg("camera"), py::kw_only(), py::arg("pixels") = 0.5,
        py::arg("min_relative_chordal") = SceneViewOptions{}.minRelativeChordal,
        "Culls nodes outside the camera's view volume and tessellates the others at `pixels` of error.");

  m.def(
      "render_scene",
      [](const Scene& scene, const std::filesystem::path& path, const std::string& view, const std::string& style,
         std::pair<int, int> size, bool perspective) {
        const RenderOptions options = MakeRenderOptions(view, style, size, perspective);
        py::gil_scoped_release release;
        RenderToFile(scene, options, path.string());
      },
      py::arg("scene"), py::arg("path"), py::kw_only(), py::arg("view") = "iso", py::arg("style") = "hidden-dashed",
      py::arg("size") = std::pair<int, int>(800, 600), py::arg("perspective") = false,
      "Draws a Scene to path (.svg or .png) as gestalt.render draws meshes; SVG groups are named after the nodes.");
}

}  // namespace gestalt::python
