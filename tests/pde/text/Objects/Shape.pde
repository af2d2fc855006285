interface Shape {
  float area();
  String name();
}

class Circle implements Shape {
  float r;
  Circle(float r) {
    this.r = r;
  }
  public float area() {
    return PI * r * r;
  }
  public String name() {
    return "circle";
  }
}

class Square implements Shape {
  float side;
  Square(float side) {
    this.side = side;
  }
  public float area() {
    return side * side;
  }
  public String name() {
    return "square";
  }
}

class Animal {
  String name;
  Animal(String name) {
    this.name = name;
  }
  void speak() {
    println(name + " makes a sound");
  }
  String describe() {
    return "an animal called " + name;
  }
}

class Dog extends Animal {
  Dog(String name) {
    super(name);
  }
  void speak() {
    super.speak();
    println(name + " barks");
  }
}
