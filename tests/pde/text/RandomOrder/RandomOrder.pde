/**
 * Random Order.
 *
 * randomSeed() fixes random()'s sequence (java.util.Random). Java
 * evaluates arguments left to right, so these lines draw the same numbers
 * in the same order every time.
 */

class Box {
  int w, h, d;
  float tilt;
  Box(int w, int h, int d, float tilt) {
    this.w = w;
    this.h = h;
    this.d = d;
    this.tilt = tilt;
  }
  public String toString() {
    return w + "x" + h + "x" + d + " @" + tilt;
  }
}

int counter = 0;

int next() {
  counter++;
  return counter * 10;
}

void setup() {
  randomSeed(42);
  println(random(1));
  println(random(10, 20));
  for (int i = 0; i < 3; i++) {
    Box b = new Box(int(random(-10, 10)), int(random(-10, 10)), int(random(100)), random(1));
    println(b);
  }
  println(random(1) - random(1));
  println(random(5) + " " + random(5));
  float[] pair = {random(1), random(2)};
  println(pair[0] + " " + pair[1]);
  println(next() - next());
  println(next() + " " + next() + " " + counter);
  int[] slots = new int[4];
  int k = 0;
  slots[k++] = k;
  slots[k] = k++ + k;
  printArray(slots);
  counter += next();
  println(counter);
  println(max(next(), next()) + " " + min(next(), next()));
  randomSeed(0);
  float x = random(100), y = random(x);
  println(x + " " + y);
}
