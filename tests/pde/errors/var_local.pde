// var.
void setup() {
  var x = 5;  // ERROR: write the variable
}
