// Removing from a list inside for (x : list): ConcurrentModificationException.
ArrayList<Integer> list = new ArrayList<Integer>();

void setup() {
  for (int i = 0; i < 5; i++) list.add(i);
  for (int x : list) {
    println("at " + x);
    if (x == 1) list.remove(0);
  }
}
