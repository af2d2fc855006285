// An array of objects starts full of null: calling a method on one stops the sketch.
Walker[] walkers = new Walker[3];

void setup() {
  walkers[0] = new Walker();
  for (int i = 0; i < walkers.length; i++) {
    println("walker " + i);
    walkers[i].step();
  }
}

class Walker {
  int steps;
  void step() {
    steps++;
    println("steps " + steps);
  }
}
