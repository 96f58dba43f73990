// The Script of scenes/script_styles.x3dv read from a file (url "script_styles.js"): a
// colour that turns with the clock, sent to the right box's Material by ROUTE.
function set_fraction(f, now) {
  var c = new SFColor(0, 0, 0);
  c.setHSV(2 * Math.PI * f, 0.7, 0.9);
  colour = c;
}
