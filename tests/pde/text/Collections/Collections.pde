/**
 * Collections.
 *
 * ArrayList and HashMap from java.util, and Processing's IntList,
 * FloatList and StringList. A HashMap is walked in its buckets' order,
 * which Java fixes from the keys' hashCode().
 */

import java.util.Map;

ArrayList<Integer> numbers = new ArrayList<Integer>();
HashMap<String, Integer> counts = new HashMap<String, Integer>();

void setup() {
  for (int i = 0; i < 6; i++) {
    numbers.add(i * i);
  }
  println(numbers);
  println(numbers.size() + " " + numbers.get(3) + " " + numbers.contains(16) + " " + numbers.indexOf(25));
  numbers.remove(0);
  numbers.set(0, 100);
  numbers.add(1, -1);
  println(numbers);
  int total = 0;
  for (int n : numbers) {
    total += n;
  }
  println("total " + total);
  for (int i = numbers.size() - 1; i >= 0; i--) {
    if (numbers.get(i) % 2 == 0) {
      numbers.remove(i);
    }
  }
  println(numbers);

  String text = "the cat and the dog and the bird saw a cat";
  for (String w : split(text, ' ')) {
    if (counts.containsKey(w)) {
      counts.put(w, counts.get(w) + 1);
    } else {
      counts.put(w, 1);
    }
  }
  println(counts);
  for (String k : counts.keySet()) {
    print(k + ":" + counts.get(k) + " ");
  }
  println();
  for (Map.Entry<String, Integer> e : counts.entrySet()) {
    if (e.getValue() > 1) println(e.getKey() + " x" + e.getValue());
  }
  counts.remove("the");
  println(counts.size() + " " + counts.containsKey("the") + " " + counts.get("cat"));

  HashMap<Integer, String> squares = new HashMap<Integer, String>();
  for (int i = 20; i > 0; i -= 3) {
    squares.put(i * i, "sq" + i);
  }
  println(squares);

  ArrayList<String> names = new ArrayList<String>();
  names.add("Zoe");
  names.add("Al");
  names.add("Mia");
  println(names + " " + names.indexOf("Mia"));
  names.remove("Al");
  println(names);

  // a list inside a map, changed through get()
  HashMap<String, ArrayList<Integer>> groups = new HashMap<String, ArrayList<Integer>>();
  for (int i = 0; i < 6; i++) {
    String parity = i % 2 == 0 ? "even" : "odd";
    if (!groups.containsKey(parity)) groups.put(parity, new ArrayList<Integer>());
    groups.get(parity).add(i * i);
  }
  println(groups.get("odd").size() + " " + groups);

  IntList scores = new IntList();
  scores.append(30);
  scores.append(10);
  scores.append(20);
  scores.appendUnique(10);
  println(scores);
  scores.sort();
  println(scores + " min " + scores.min() + " max " + scores.max() + " sum " + scores.sum());
  scores.increment(1);
  scores.reverse();
  println(scores.get(0) + " " + scores.hasValue(11) + " " + scores.index(30));
  int[] copied = scores.array();
  println(scores.join(":") + " " + copied.length + " " + copied[0]);
  FloatList temps = new FloatList();
  temps.append(21.5);
  temps.append(19.25);
  temps.append(-3);
  println(temps);
  temps.sort();
  println(temps.get(0) + " " + temps.max() + " " + temps.sum());
  StringList words = new StringList();
  words.append("delta");
  words.append("alpha");
  words.sort();
  println(words + " " + words.hasValue("alpha"));
  println(temps.join(" ") + " " + temps.array().length + " " + words.join("+") + " " + words.array()[1]);
  for (String w : words) {
    println(w.toUpperCase());
  }
}
