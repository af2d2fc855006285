class Particle {
  PVector location;
  PVector velocity;
  float life = 255;

  Particle(PVector start) {
    location = start.copy();
    velocity = new PVector(random(-1.5, 1.5), random(-2, 0));
  }

  void update(PVector force) {
    velocity.add(force);
    location.add(velocity);
    life -= 9;
  }

  void display() {
    fill(255, life);
    pushMatrix();
    translate(location.x, location.y, 0);
    sphere(6);
    popMatrix();
  }

  boolean isDead() {
    return life < 0;
  }
}
