// The unit tests link the API layer without a sketch; nothing calls these.
void draw() {}
