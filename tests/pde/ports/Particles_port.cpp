// Particles_port.cpp - a hand port of tests/pde/pixels/Particles: the particles in a vector by
// value (nothing aliases them here), random() called in Java's order.
#include "processing.h"

#include <vector>

struct Particle {
  PVector location, velocity;
  float life = 255;
  explicit Particle(PVector start) : location(start) {
    float vx = random(-1.5f, 1.5f);
    float vy = random(-2, 0);
    velocity = PVector(vx, vy);
  }
  void update(const PVector& force) {
    velocity.add(force);
    location.add(velocity);
    life -= 9;
  }
  void display() const {
    fill(255, life);
    pushMatrix();
    translate(location.x, location.y, 0);
    sphere(6);
    popMatrix();
  }
  bool isDead() const { return life < 0; }
};

std::vector<Particle> particles;
PVector gravity(0, 0.15f);

void setup() {
  size(200, 200, P3D);
  noStroke();
  randomSeed(3);
}

void draw() {
  background(0);
  particles.push_back(Particle(PVector(width / 2, 50)));
  particles.push_back(Particle(PVector(width / 2 + 20, 40)));
  for (int i = int(particles.size()) - 1; i >= 0; i--) {
    Particle& p = particles[size_t(i)];
    p.update(gravity);
    p.display();
    if (p.isDead()) particles.erase(particles.begin() + i);
  }
}
