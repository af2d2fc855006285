/**
 * Objects.
 *
 * Classes in their own tabs (Ball.pde, Shape.pde): constructors, fields
 * that start at 0, this., references that name one object, null, arrays
 * and lists of objects, interfaces, extends and super, toString().
 */

Ball[] balls = new Ball[3];
ArrayList<Shape> shapes = new ArrayList<Shape>();

void setup() {
  for (int i = 0; i < balls.length; i++) {
    balls[i] = new Ball(i * 10, 5);
  }
  Ball first = balls[0];
  first.move(3);
  println(balls[0].x + " " + balls[0].speed + " " + balls[0].hits);
  Ball other = new Ball(1, 2);
  println(first == balls[0]);
  println(first == other);
  println(other);
  Ball none = null;
  println(none == null);
  println("count " + Ball.count);
  shapes.add(new Circle(2));
  shapes.add(new Square(3));
  shapes.add(new Circle(1));
  float total = 0;
  for (Shape s : shapes) {
    total += s.area();
    println(s.name() + " " + s.area());
  }
  println("total " + total);
  Shape s0 = shapes.get(0);
  if (s0 instanceof Circle) {
    Circle c = (Circle) s0;
    println("radius " + c.r);
  }
  println(shapes.get(1) instanceof Circle);
  Dog d = new Dog("Rex");
  d.speak();
  Animal a = d;
  a.speak();
  println(a.describe());
}
