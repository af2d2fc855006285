// mixture_grid.pde - benchmark scene (Processing Java, for processing.js): a grid of 77 boxes
// under a point, a directional and a spot light. The same sketch as mixture_grid.cpp.

void setup() {
  size(640, 360, P3D);
  noStroke();
}

void threeLights() {
  pointLight(150, 100, 0, 200, -150, 0);
  directionalLight(0, 102, 255, 1, 0, 0);
  spotLight(255, 255, 109, 0, 40, 200, 0, -0.5, -0.5, PI / 2, 2);
}

void draw() {
  threeLights();
  background(0);
  float turnY = map(mouseX, 0, width, 0, PI), turnX = map(mouseY, 0, height, 0, PI);
  for (int column = 0; column <= 10; column++) {
    for (int row = 0; row <= 6; row++) {
      pushMatrix();
      translate(column * 60, row * 60);
      rotateY(turnY);
      rotateX(turnX);
      box(90);
      popMatrix();
    }
  }
}
