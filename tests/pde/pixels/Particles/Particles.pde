/**
 * Particles.
 *
 * A list of particles (a class in its own tab, with PVectors): each
 * frame adds two, moves them all, and removes the faded ones while
 * walking the list backwards.
 */
// frames: 30

ArrayList<Particle> particles = new ArrayList<Particle>();
PVector gravity = new PVector(0, 0.15);

void setup() {
  size(200, 200, P3D);
  noStroke();
  randomSeed(3);
}

void draw() {
  background(0);
  particles.add(new Particle(new PVector(width / 2, 50)));
  particles.add(new Particle(new PVector(width / 2 + 20, 40)));
  for (int i = particles.size() - 1; i >= 0; i--) {
    Particle p = particles.get(i);
    p.update(gravity);
    p.display();
    if (p.isDead()) {
      particles.remove(i);
    }
  }
}
