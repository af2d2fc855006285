/**
 * Control.
 *
 * switch with and without break (Java runs on into the next case), a
 * switch on a String, loops with break and continue, a labelled break,
 * do-while, and a recursive function.
 */

final int LIMIT = 5;

void setup() {
  for (int i = 0; i < LIMIT; i++) {
    switch (i) {
      case 0:
        println("zero");
      case 1:
        println("zero or one");
        break;
      case 2:
      case 3:
        println("two or three");
        break;
      default:
        println("other " + i);
    }
  }
  char grade = 'B';
  switch (grade) {
    case 'A': println("top"); break;
    case 'B': println("good"); break;
    default: println("?");
  }
  String cmd = "stop";
  switch (cmd) {
    case "go":
      println("going");
      break;
    case "stop":
      println("stopping");
      break;
    default:
      println("unknown");
  }
  outer:
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 4; j++) {
      if (j == 2) continue outer;
      if (i == 3) break outer;
      print(i + "" + j + " ");
    }
  }
  println();
  int n = 0;
  do {
    n += 3;
  } while (n < 10);
  println(n);
  int w = 100;
  while (true) {
    w /= 3;
    if (w < 5) break;
  }
  println(w);
  println(fib(20) + " " + factorial(20));
  for (int i = 0, j = 10; i < j; i += 3, j -= 2) print(i * j + " ");
  println();
  println(sumTo(100));
}

int fib(int n) {
  if (n < 2) return n;
  return fib(n - 1) + fib(n - 2);
}

long factorial(int n) {
  return n <= 1 ? 1 : n * factorial(n - 1);
}

int sumTo(int n) {
  int s = 0;
  for (int i = 1; i <= n; i++) {
    if (i % 7 == 0) continue;
    s += i;
  }
  return s;
}
