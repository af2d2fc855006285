/**
 * Side effects.
 *
 * Java evaluates every operand left to right, and a compound assignment
 * reads its target before the right side runs; C++ leaves some of these
 * orders open. Each line prints what Java prints.
 */

int calls = 0;
int[] slots = new int[4];

int next() {
  calls++;
  return calls;
}

void setup() {
  int i = 1;
  i += i++;                      // the old i (1) plus 1: 2
  println(i);
  int x = 10;
  x = x++ + ++x;                 // 10 + 12
  println(x);
  println(next() - next() * next());
  int k = 0;
  slots[k++] += k;               // slots[0] = 0 + 1
  slots[k] = k++ * 10 + k;       // slots[1] = 10 + 2
  printArray(slots);
  boolean b = calls > 5 && next() > 0;   // next() is not called
  println(b + " " + calls);
  String s = "";
  for (int n = 0; n < 3; n++) s += n + next();
  println(s);
  println(calls + " " + (calls = 100) + " " + calls);
}
