// materialProperties.cpp - exercise 13.1 of the chapter: tune ambient, emissive, shininess and
// specular (and fill) to make objects that look like metal, plastic and a light bulb.
//
// What it teaches: which material term makes which look (docs/material-properties.md).
// Metal: a dark diffuse colour with a highlight in the metal's own colour (coloured specular)
// and a high shininess. Plastic: a coloured diffuse body under a white, smaller highlight.
// Light bulb: emissive, which glows on the unlit side too (and lights nothing else).
// The three spheres share one set of lights: a directional light with lightSpecular(255)
// declared before it (P3D's specular is 0 otherwise) and a dim ambient light.
//
// Controls:
//   1 2 3        pick the object: metal, plastic, bulb
//   f a s e h    pick the property: fill, ambient, specular, emissive, shininess
//   r g b w      pick the channel of a colour: red, green, blue, or w = all three
//   UP / DOWN    change the value (colours by 5 in 0..255, shininess by 1 in 1..200)
//   drag         the mouse's x sets the value (left = 0, right = 255 or 200)
//   p            print the picked material as Processing calls, ready to paste
//   l            turn lightSpecular(255) off and on: without it no material has a highlight
#include "processing.h"

// One material: the values of fill(), ambient(), specular(), emissive() and shininess().
struct Material {
    const char* name;
    float fill[3], ambient[3], specular[3], emissive[3];
    float shininess;
};

Material materials[3] = {
    // metal (gold): little diffuse, a highlight in the metal's colour, sharp
    {"metal",   {90, 70, 25},  {90, 70, 25},  {255, 210, 90},  {0, 0, 0},     30},
    // plastic (red): a coloured diffuse body, a white highlight
    {"plastic", {200, 30, 30}, {200, 30, 30}, {200, 200, 200}, {0, 0, 0},     20},
    // light bulb: emits its colour whether it is lit or not; no highlight
    {"bulb",    {60, 55, 40},  {60, 55, 40},  {0, 0, 0},       {230, 200, 110}, 1},
};

int selected = 0;     // which object: 0 metal, 1 plastic, 2 bulb
char property = 's';  // f, a, s, e or h
int channel = -1;     // 0 red, 1 green, 2 blue, -1 all three
boolean isLightSpecular = true;

// The colour being edited (nullptr for shininess).
float* selectedColor(){
    Material& m = materials[selected];
    switch(property){
        case 'f': return m.fill;
        case 'a': return m.ambient;
        case 's': return m.specular;
        case 'e': return m.emissive;
    }
    return nullptr;
}

// Sets the selected value (or adds to it when `relative`), kept in range.
void changeValue(float v, boolean relative){
    float* c = selectedColor();
    if(c == nullptr){
        float& s = materials[selected].shininess;
        s = constrain(relative ? s + v : v, 1.0f, 200.0f);
        return;
    }
    for(int i = 0; i < 3; i++){
        if(channel == -1 || channel == i) c[i] = constrain(relative ? c[i] + v : v, 0.0f, 255.0f);
    }
}

std::string rgb(const char* call, const float* c){
    return std::string(call) + "(" + std::to_string(int(c[0])) + ", " + std::to_string(int(c[1])) + ", " +
           std::to_string(int(c[2])) + ");";
}

// The material as Processing calls, in the order a sketch would use them.
std::string calls(const Material& m){
    return rgb("fill", m.fill) + " " + rgb("ambient", m.ambient) + " " + rgb("specular", m.specular) +
           " shininess(" + std::to_string(int(m.shininess)) + "); " + rgb("emissive", m.emissive);
}

void setup(){
    size(720, 480, P3D);
    noStroke();
    sphereDetail(60);
}

void keyPressed(){
    if(key == '1' || key == '2' || key == '3') selected = key - '1';
    if(key == 'f' || key == 'a' || key == 's' || key == 'e' || key == 'h') property = key;
    if(key == 'r') channel = 0;
    if(key == 'g') channel = 1;
    if(key == 'b') channel = 2;
    if(key == 'w') channel = -1;
    if(key == CODED && keyCode == UP) changeValue(property == 'h' ? 1 : 5, true);
    if(key == CODED && keyCode == DOWN) changeValue(property == 'h' ? -1 : -5, true);
    if(key == 'l') isLightSpecular = !isLightSpecular;
    if(key == 'p'){
        println(std::string("// ") + materials[selected].name);
        println(calls(materials[selected]));
    }
}

void mouseDragged(){
    if(property == 'h') changeValue(round(map(mouseX, 0, width, 1, 200)), false);
    else changeValue(round(map(mouseX, 0, width, 0, 255)), false);
}

// One line of the value list: the property's call, marked when it is the one being edited.
void valueLine(int i, char p, const std::string& s, float x, float y){
    boolean mark = i == selected && p == property;
    if(mark) fill(255, 220, 0);
    else fill(200);
    std::string ch = channel == -1 ? "" : std::string("  [") + "rgb"[channel] + "]";
    text((mark ? "> " : "  ") + s + (mark && p != 'h' ? ch : ""), x, y);
}

void draw(){
    background(32);
    // fill() and ambient() are both called for every sphere, every frame: once a sketch has
    // called ambient(), fill() no longer sets the ambient colour (as in Processing), so
    // editing fill here leaves ambient as it was (docs/material-properties.md).
    if(isLightSpecular) lightSpecular(255, 255, 255);  // before the light: P3D's specular is 0 otherwise
    directionalLight(255, 255, 255, 1, 0.5, -0.5);
    ambientLight(64, 64, 64);
    for(int i = 0; i < 3; i++){
        Material& m = materials[i];
        pushMatrix();
        // Processing's default camera, as in the chapter's sketches: the outer spheres, 210
        // pixels off the view axis, come out about 11 % wider than tall (perspective stretch;
        // the figure examples avoid it with a long lens).
        translate(width / 2 + (i - 1) * 210, 180, 0);
        fill(m.fill[0], m.fill[1], m.fill[2]);
        ambient(m.ambient[0], m.ambient[1], m.ambient[2]);
        specular(m.specular[0], m.specular[1], m.specular[2]);
        shininess(m.shininess);
        emissive(m.emissive[0], m.emissive[1], m.emissive[2]);
        sphere(80);
        popMatrix();
    }
    // The text: unlit (as Processing draws it after noLights()).
    noLights();
    textSize(20);
    textAlign(CENTER);
    for(int i = 0; i < 3; i++){
        if(i == selected) fill(255, 220, 0);
        else fill(255);
        text(std::string(i == selected ? "> " : "") + std::to_string(i + 1) + " " + materials[i].name,
             width / 2 + (i - 1) * 210, 40);
    }
    textSize(12);
    textAlign(LEFT);
    for(int i = 0; i < 3; i++){
        Material& m = materials[i];
        float x = width / 2 + (i - 1) * 210 - 90, y = 320;
        valueLine(i, 'f', rgb("fill", m.fill), x, y);
        valueLine(i, 'a', rgb("ambient", m.ambient), x, y + 18);
        valueLine(i, 's', rgb("specular", m.specular), x, y + 36);
        valueLine(i, 'e', rgb("emissive", m.emissive), x, y + 54);
        valueLine(i, 'h', "shininess(" + std::to_string(int(m.shininess)) + ");", x, y + 72);
    }
    fill(150);
    textAlign(CENTER);
    text("1 2 3 object   f a s e h property   r g b w channel   UP/DOWN or drag: value   p: print",
         width / 2, height - 34);
    text(isLightSpecular ? "l: lightSpecular(255) is on" : "l: lightSpecular is off (0): no highlights",
         width / 2, height - 14);
}
