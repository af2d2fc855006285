// toroid.pde - benchmark scene (Processing Java, for processing.js): a torus of 61
// beginShape(QUAD_STRIP) strips, 4,838 triangles, spinning under lights(). Same as toroid.cpp.

int kPoints = 40, kSegments = 60;
float kRingRadius = 60, kLatheRadius = 100;
float[] ringX = new float[kPoints + 1], ringZ = new float[kPoints + 1];
float[] lastX = new float[kPoints + 1], lastY = new float[kPoints + 1], lastZ = new float[kPoints + 1];

void setup() {
  size(640, 360, P3D);
  float angle = 0;
  for (int i = 0; i <= kPoints; i++) {
    ringX[i] = kLatheRadius + sin(radians(angle)) * kRingRadius;
    ringZ[i] = cos(radians(angle)) * kRingRadius;
    angle += 360.0 / kPoints;
  }
}

void draw() {
  background(50, 64, 42);
  lights();
  noStroke();
  fill(150, 195, 125);
  translate(width / 2, height / 2, -100);
  rotateX(frameCount * PI / 150);
  rotateY(frameCount * PI / 170);
  rotateZ(frameCount * PI / 90);
  float lathe = 0;
  for (int s = 0; s <= kSegments; s++) {
    beginShape(QUAD_STRIP);
    for (int i = 0; i <= kPoints; i++) {
      if (s > 0) vertex(lastX[i], lastY[i], lastZ[i]);
      lastX[i] = cos(radians(lathe)) * ringX[i];
      lastY[i] = sin(radians(lathe)) * ringX[i];
      lastZ[i] = ringZ[i];
      vertex(lastX[i], lastY[i], lastZ[i]);
    }
    endShape();
    lathe += 360.0 / kSegments;
  }
}
