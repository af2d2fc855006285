// Orbit: a sketch of a student's project (two tabs), built with find_package(p3d).
Moon moon = new Moon(60);

void setup() {
  size(160, 120, P3D);
  noStroke();
  println("orbit " + moon.radius);
}

void draw() {
  background(0);
  lights();
  translate(width / 2, height / 2, 0);
  sphere(25);
  moon.show(frameCount * 0.1);
}
