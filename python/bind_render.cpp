// Bindings of render/camera.h.
#include "python/common.h"
#include "python/render_options.h"
#include "python/solid_arg.h"
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "io/png_writer.h"
#include "io/render_file.h"
#include "render/camera.h"
#include "render/framing.h"

namespace gestalt::python {

void BindRender(py::module_& m) {
  py::class_<Camera>(m, "Camera",
      "The viewing pipeline as 4x4 matrices: clip_from_world = projection * camera_from_world.\n"
      "Setters return the camera, so calls chain: Camera.look_at(...).perspective(...).viewport(...).")
      .def_static("look_at",
                  [](const Vec3Arg& eye, const Vec3Arg& target, const Vec3Arg& up) {
                    return Camera::LookAt(eye, target, up);
                  },
                  py::arg("eye"), py::arg("target"), py::arg("up"),
                  "Looks from eye toward target; up must not be parallel to the view direction.")
      .def("orthographic", &Camera::Orthographic, py::arg("half_width"), py::arg("half_height"), py::arg("near"),
           py::arg("far"), py::return_value_policy::reference_internal,
           "Parallel projection of [-half_width, half_width] x [-half_height, half_height], depth [near, far].")
      .def("perspective", &Camera::Perspective, py::arg("fov_y"), py::arg("aspect"), py::arg("near"),
           py::arg("far"), py::return_value_policy::reference_internal,
           "Perspective projection: vertical field of view fov_y (radians), aspect = width / height.")
      .def("viewport", &Camera::Viewport, py::arg("width"), py::arg("height"),
           py::return_value_policy::reference_internal,
           "Output size in pixels; the window widens in x or y to keep its aspect ratio.")
      .def_property_readonly("camera_from_world", [](const Camera& c) { return Transform(c.CameraFromWorld()); },
                             "World to camera coordinates (a Transform).")
      .def_property_readonly("clip_from_world", &Camera::ClipFromWorld, "World to clip coordinates (a Transform).")
      .def("to_pixel", [](const Camera& c, const Vec3Arg& p) { return ToNumpy(c.ToPixel(p)); }, py::arg("world"),
           "Pixel coordinates (x right, y down) and depth in [-1, 1] of a world point.")
      .def_property_readonly("width", &Camera::Width, "Width in pixels.")
      .def_property_readonly("height", &Camera::Height, "Height in pixels.")
      .def_property_readonly("is_perspective", &Camera::IsPerspective, "True for a perspective projection.");

  m.def(
      "render",
      [](py::object meshes, const std::filesystem::path& path, const std::string& view, const std::string& style,
         std::pair<int, int> size, bool perspective, const std::vector<std::string>& colors, double lineWidth,
         const std::string& lineColor, const std::string& shading, const std::vector<std::string>& lights,
         double ambient, const std::string& material, const std::string& shadows, bool depthCue,
         const std::vector<double>& transparency, const std::string& texture, const std::string& bump) {
        // Meshes as they are; every other solid result (Solid, Tessellated, CsgTree, ...) through
        // its Solid's rounded mesh, which `solids` keeps alive.
        std::vector<Solid> solids;
        std::vector<py::handle> items;
        if (py::isinstance<py::sequence>(meshes) && !py::hasattr(meshes, "mesh")) {
          for (py::handle h : meshes) items.push_back(h);
        } else {
          items.push_back(meshes);
        }
        solids.reserve(items.size());
        std::vector<const Mesh*> objects;
        for (py::handle h : items) {
          if (py::isinstance<Mesh>(h)) {
            objects.push_back(&Checked(h.cast<const Mesh&>(), "render"));
          } else {
            solids.push_back(h.cast<SolidArg>().solid);
            objects.push_back(&solids.back().ToMesh());
          }
        }
        RenderOptions options = MakeRenderOptions(view, style, size, perspective);
        ApplyShading({colors, lights, transparency, lineWidth, lineColor, shading, shadows, material, texture, bump, ambient,
                      depthCue},
                     options);
        py::gil_scoped_release release;
        RenderToFile(objects, options, path.string());
      },
      py::arg("meshes"), py::arg("path"), py::kw_only(), py::arg("view") = "iso", py::arg("style") = "hidden-dashed",
      py::arg("size") = std::pair<int, int>(800, 600), py::arg("perspective") = false,
      py::arg("colors") = std::vector<std::string>{}, py::arg("line_width") = 1.0, py::arg("line_color") = "#000000",
      py::arg("shading") = "phong", py::arg("lights") = std::vector<std::string>{}, py::arg("ambient") = 1.0,
      py::arg("material") = "", py::arg("shadows") = "none", py::arg("depth_cue") = false,
      py::arg("transparency") = std::vector<double>{}, py::arg("texture") = "", py::arg("bump") = "",
      "Draws a Mesh, Solid or any solid result, or a list of them (one object each), to path (.svg or\n"
      ".png; str or os.PathLike), as `gestalt render` does.\n"
      "view: iso, front, back, top, bottom, right, left or 'x,y,z' (direction from the model toward the eye).\n"
      "style: hidden-line, hidden-dashed, painter, shaded (needs .png), silhouette (one height-field mesh on\n"
      "a regular x-y grid, as terrain() makes), raycast-depth, raycast-normal or raycast-id (ray casting,\n"
      "needs .png). size: (width, height).\n"
      "colors: one per mesh, '#rrggbb', 'hsv(h,s,v)' or 'hls(h,l,s)'. line_width, line_color: visible lines.\n"
      "Shaded style: shading 'flat', 'gouraud' or 'phong'; lights as `gestalt render --light` takes them\n"
      "('directional:x,y,z', 'point:x,y,z', 'spot:x,y,z:dx,dy,dz:cone[:exponent]', each optionally\n"
      "'@colour'); ambient intensity; material 'ka,kd,ks,exponent'; shadows 'none', 'hard' or 'soft'\n"
      "(per pixel with phong); depth_cue fades toward the background with depth. transparency: one R_t in\n"
      "[0, 1] per mesh (painter and shaded styles). texture 'checker:S' (solid 3D checkerboard), bump\n"
      "'ripple:A:L' (bump map A sin(2 pi x / L) sin(2 pi y / L)).");

  m.def(
      "read_png",
      [](const std::filesystem::path& path) {
        const Image image = ReadPng(path.string());
        std::vector<std::uint8_t> rgba = image.ToRgba8();
        py::array_t<std::uint8_t> out({image.Height(), image.Width(), 4});
        std::copy(rgba.begin(), rgba.end(), out.mutable_data());
        return out;
      },
      py::arg("path"),
      "Reads a PNG file (any kind libpng reads) as a uint8 numpy array of shape (height, width, 4), RGBA,\n"
      "row 0 at the top. A missing file raises gestalt.FileMissingError (a FileNotFoundError), a broken\n"
      "one ParseError naming it.");
}

}  // namespace gestalt::python
