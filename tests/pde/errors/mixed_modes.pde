// Code outside functions in a sketch that has functions.
int x = 5;
x = x + 1;  // ERROR: a statement outside any function
void setup() {}
