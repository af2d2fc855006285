void fillValues() {
  for (int i = 0; i <= values.length; i++) {
    println("filling " + i);
    values[i] = i * i;
  }
}
