// surface() in a boolean: a height map cut by a cylinder, scaled.
difference() {
  scale([2, 2, 0.1]) surface(file = "surface_image.png", center = true);
  cylinder(r = 2, h = 50, center = true, $fn = 16);
}
