// Included by syntax_error.glsl: four lines, so a wrong line map would point elsewhere.
float helper() {
    return 1.0;
}
