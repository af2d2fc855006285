// An anonymous class.
interface Action { void go(); }
void setup() {
  Action a = new Action() {  // ERROR: an anonymous class
    public void go() { println("go"); }
  };
}
