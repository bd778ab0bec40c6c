// surface() of a .dat with negative heights and a short row, plain and centred.
surface(file = "surface_negative.dat");
translate([6, 0, 0]) surface(file = "surface_negative.dat", center = true);
