class Moon {
  float radius;
  Moon(float radius) {
    this.radius = radius;
  }
  void show(float angle) {
    pushMatrix();
    rotateY(angle);
    translate(radius, 0, 0);
    sphere(8);
    popMatrix();
  }
}
