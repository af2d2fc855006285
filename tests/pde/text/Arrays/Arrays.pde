/**
 * Arrays.
 *
 * Arrays are objects in Java: a copy of the variable names the same array.
 * new, initialisers, length, 2-D arrays, for-each, and Processing's array
 * functions append(), expand(), subset(), concat(), reverse(), sort().
 */

int[] numbers = {5, 3, 9, 1};
float[][] grid = new float[3][4];
String[] names = new String[2];

void setup() {
  println(numbers.length);
  int[] alias = numbers;
  alias[0] = 50;
  println(numbers[0]);
  int[] copy = numbers.clone();
  copy[1] = 30;
  println(numbers[1] + " " + copy[1]);
  for (int i = 0; i < grid.length; i++) {
    for (int j = 0; j < grid[i].length; j++) {
      grid[i][j] = i * 10 + j * 0.5;
    }
  }
  println(grid[2][3] + " " + grid[1].length);
  println(names[0] + " " + names.length);
  int sum = 0;
  for (int n : numbers) {
    sum += n;
  }
  println("sum " + sum);
  numbers = append(numbers, 7);
  println(numbers.length + " " + numbers[4]);
  int[] sorted = sort(numbers);
  printArray(sorted);
  println(sorted);
  int[] back = reverse(sorted);
  println(back[0] + " " + back[back.length - 1]);
  int[] part = subset(back, 1, 2);
  println(part[0] + part[1]);
  int[] both = concat(part, part);
  println(both.length);
  int[] bigger = expand(part, 5);
  println(bigger.length + " " + bigger[4]);
  float[] fs = {1, 2.5, -3};
  println(fs[0] + fs[1] + fs[2]);
  printArray(fs);
  String[] words = {"pear", "apple", "fig"};
  printArray(sort(words));
  println(words);
  boolean[] flags = new boolean[3];
  flags[1] = true;
  printArray(flags);
  char[] cs = {'x', 'y'};
  printArray(cs);
  int[][] jagged = new int[3][];
  jagged[0] = new int[] {1};
  jagged[2] = new int[] {1, 2, 3};
  println(jagged[1] == null);
  println(jagged[2].length);
  int[][] table = {{1, 2}, {3, 4, 5}};
  println(table[1][2] + table[0][1]);
  int[] target = new int[4];
  arrayCopy(table[1], 0, target, 1, 3);
  printArray(target);
}
