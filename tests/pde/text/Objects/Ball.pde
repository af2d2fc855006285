class Ball {
  float x, y;
  float speed = 1.5;
  int hits;
  static int count = 0;

  Ball(float x, float y) {
    this.x = x;
    this.y = y;
    count++;
  }

  void move(float dx) {
    x += dx * speed;
    hits++;
  }

  public String toString() {
    return "Ball(" + x + ", " + y + ")";
  }
}
