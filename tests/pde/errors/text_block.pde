// A text block.
void setup() {
  String s = """  // ERROR: a text block
    hello
    """;
}
