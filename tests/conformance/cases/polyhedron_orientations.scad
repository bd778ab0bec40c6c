// polyhedron() listed clockwise (OpenSCAD's convention) and counter-clockwise (inward), alone
// and united with a cube.
pts = [[0,0,0],[2,0,0],[2,2,0],[0,2,0],[0,0,2],[2,0,2],[2,2,2],[0,2,2]];
cw = [[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2],[7,4,0,3]];
polyhedron(pts, cw);
translate([3, 0, 0]) polyhedron(pts, [for (f = cw) [for (i = [len(f) - 1:-1:0]) f[i]]]);
translate([4, 1, 1]) cube(2);
