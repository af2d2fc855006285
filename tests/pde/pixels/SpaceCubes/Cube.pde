class Cube {
  int w, h, d;
  int shiftX, shiftY, shiftZ;

  Cube(int w, int h, int d, int shiftX, int shiftY, int shiftZ) {
    this.w = w;
    this.h = h;
    this.d = d;
    this.shiftX = shiftX;
    this.shiftY = shiftY;
    this.shiftZ = shiftZ;
  }

  // Six faces as quads; the half sizes use int division, as Java does.
  void drawCube() {
    beginShape(QUADS);
    vertex(-w/2 + shiftX, -h/2 + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, -h/2 + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, h + shiftY, -d/2 + shiftZ);
    vertex(-w/2 + shiftX, h + shiftY, -d/2 + shiftZ);

    vertex(-w/2 + shiftX, -h/2 + shiftY, d + shiftZ);
    vertex(w + shiftX, -h/2 + shiftY, d + shiftZ);
    vertex(w + shiftX, h + shiftY, d + shiftZ);
    vertex(-w/2 + shiftX, h + shiftY, d + shiftZ);

    vertex(-w/2 + shiftX, -h/2 + shiftY, -d/2 + shiftZ);
    vertex(-w/2 + shiftX, -h/2 + shiftY, d + shiftZ);
    vertex(-w/2 + shiftX, h + shiftY, d + shiftZ);
    vertex(-w/2 + shiftX, h + shiftY, -d/2 + shiftZ);

    vertex(w + shiftX, -h/2 + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, -h/2 + shiftY, d + shiftZ);
    vertex(w + shiftX, h + shiftY, d + shiftZ);
    vertex(w + shiftX, h + shiftY, -d/2 + shiftZ);

    vertex(-w/2 + shiftX, -h/2 + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, -h/2 + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, -h/2 + shiftY, d + shiftZ);
    vertex(-w/2 + shiftX, -h/2 + shiftY, d + shiftZ);

    vertex(-w/2 + shiftX, h + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, h + shiftY, -d/2 + shiftZ);
    vertex(w + shiftX, h + shiftY, d + shiftZ);
    vertex(-w/2 + shiftX, h + shiftY, d + shiftZ);
    endShape();

    rotateY(radians(1));
    rotateX(radians(1));
    rotateZ(radians(1));
  }
}
