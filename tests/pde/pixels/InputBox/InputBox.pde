/**
 * Input Box.
 *
 * mousePressed and keyPressed as variables (and mousePressed() as the
 * callback), key == CODED with keyCode: the arrow keys move the box, a
 * press of the mouse lights it, the left button red and the right blue.
 */

float x = 0, y = 0;
int presses = 0;
boolean big = false;

void setup() {
  size(200, 160, P3D);
  noStroke();
}

void mousePressed() {
  presses++;
}

void keyPressed() {
  if (key == CODED) {
    if (keyCode == LEFT) x -= 10;
    else if (keyCode == RIGHT) x += 10;
    else if (keyCode == UP) y -= 10;
    else if (keyCode == DOWN) y += 10;
  } else if (key == 'b') {
    big = !big;
  }
}

void draw() {
  background(keyPressed ? 60 : 20);
  lights();
  if (mousePressed) {
    if (mouseButton == LEFT) fill(255, 60, 60);
    else fill(60, 60, 255);
  } else {
    fill(200);
  }
  translate(width / 2 + x, height / 2 + y, 0);
  rotateY(presses * 0.3);
  rotateX(0.4);
  box(big ? 70 : 40);
}
