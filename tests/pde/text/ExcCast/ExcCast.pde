// A cast to the wrong class: ClassCastException.
class Fruit {}
class Apple extends Fruit {}
class Pear extends Fruit {}

void setup() {
  Fruit f = new Pear();
  println(f instanceof Apple);
  Apple a = (Apple) f;
  println(a);
}
