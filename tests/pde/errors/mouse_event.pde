// The MouseEvent form of mousePressed.
void mousePressed(MouseEvent e) {  // ERROR: write void mousePressed()
}
void setup() {}
