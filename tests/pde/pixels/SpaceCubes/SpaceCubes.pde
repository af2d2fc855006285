/**
 * Space Cubes.
 *
 * Cubes of random sizes at random places (a Cube class in its own tab).
 * Java evaluates the six random() arguments of new Cube(...) left to
 * right, so a seed always builds the same cubes.
 */

float angle;
int limit = 60;
Cube[] cubes = new Cube[limit];

void setup() {
  size(240, 180, P3D);
  noStroke();
  randomSeed(7);
  for (int i = 0; i < cubes.length; i++) {
    cubes[i] = new Cube(int(random(-10, 10)), int(random(-10, 10)),
                        int(random(-10, 10)), int(random(-90, 90)),
                        int(random(-90, 90)), int(random(-90, 90)));
  }
}

void draw() {
  background(0);
  fill(200);
  pointLight(51, 102, 255, 65, 60, 100);
  pointLight(200, 40, 60, -65, -60, -150);
  ambientLight(70, 70, 10);
  translate(width / 2, height / 2, -100 + mouseX * 0.5);
  rotateY(radians(angle));
  rotateX(radians(angle));
  for (int i = 0; i < cubes.length; i++) {
    cubes[i].drawCube();
  }
  angle += 5;
}
