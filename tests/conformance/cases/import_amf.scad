// Our own case: import() of AMF (objects united, as OpenSCAD 2021.01; volumes of one mesh;
// materials and metadata ignored), rotated and cut.
import("import_amf.amf");
translate([0, 10, 0]) difference() { rotate([0, 0, 30]) import("import_amf.amf"); translate([1, 1, -1]) cylinder(r = 1, h = 10, $fn = 12); }
