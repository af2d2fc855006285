void setup(){
    size(400, 300, P3D);
    noStroke();
    fill(0, 192, 192);
}

void draw(){
    sphereDetail(128);
    background(32);
    lightSpecular(255, 255, 255);
    directionalLight(255, 255, 255, -.5, .5, -1);
    specular(255, 255, 255);
    shininess(map(mouseX, 0, width, 1, 500));
    translate(width / 2, height / 2, 0);
    sphere(100);
}
