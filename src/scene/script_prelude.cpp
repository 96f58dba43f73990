// The ECMAScript side of the X3D binding (ISO/IEC 19777-1): the SF and MF field objects, run
// in each Script's heap before its own code. Written in ECMAScript 5 (what duktape runs), as
// plain objects with the fields as properties, so that a script reads and writes them at the
// engine's speed; script_runtime.cpp converts them to and from field values by the field's
// declared type.
#include "scene/script_prelude.h"

namespace scene::detail {

const char* const kScriptPrelude = R"js(
(function (global) {
  'use strict';
  function accessors(proto, names) {  // v[0] is v.x (19777-1: the SF vectors index as arrays)
    names.forEach(function (name, i) {
      Object.defineProperty(proto, String(i), {
        get: function () { return this[name]; },
        set: function (v) { this[name] = Number(v); }
      });
    });
    proto.toString = function () {
      var self = this;
      return names.map(function (n) { return String(self[n]); }).join(' ');
    };
  }
  function num(v, d) { return v === undefined ? d : Number(v); }

  function SFVec2f(x, y) { this.x = num(x, 0); this.y = num(y, 0); }
  accessors(SFVec2f.prototype, ['x', 'y']);
  SFVec2f.prototype.add = function (v) { return new this.constructor(this.x + v.x, this.y + v.y); };
  SFVec2f.prototype.subtract = function (v) { return new this.constructor(this.x - v.x, this.y - v.y); };
  SFVec2f.prototype.multiply = function (s) { return new this.constructor(this.x * s, this.y * s); };
  SFVec2f.prototype.divide = function (s) { return new this.constructor(this.x / s, this.y / s); };
  SFVec2f.prototype.dot = function (v) { return this.x * v.x + this.y * v.y; };
  SFVec2f.prototype.norm = function () { return Math.sqrt(this.dot(this)); };
  SFVec2f.prototype.normalize = function () { var l = this.norm(); return l ? this.divide(l) : new this.constructor(0, 0); };
  SFVec2f.prototype.negate = function () { return this.multiply(-1); };
  SFVec2f.prototype.distance = function (v) { return this.subtract(v).norm(); };
  SFVec2f.prototype.lerp = function (v, t) { return this.add(v.subtract(this).multiply(t)); };

  function SFVec3f(x, y, z) { this.x = num(x, 0); this.y = num(y, 0); this.z = num(z, 0); }
  accessors(SFVec3f.prototype, ['x', 'y', 'z']);
  SFVec3f.prototype.add = function (v) { return new this.constructor(this.x + v.x, this.y + v.y, this.z + v.z); };
  SFVec3f.prototype.subtract = function (v) { return new this.constructor(this.x - v.x, this.y - v.y, this.z - v.z); };
  SFVec3f.prototype.multiply = function (s) { return new this.constructor(this.x * s, this.y * s, this.z * s); };
  SFVec3f.prototype.multVec = function (v) { return new this.constructor(this.x * v.x, this.y * v.y, this.z * v.z); };
  SFVec3f.prototype.divide = function (s) { return new this.constructor(this.x / s, this.y / s, this.z / s); };
  SFVec3f.prototype.divVec = function (v) { return new this.constructor(this.x / v.x, this.y / v.y, this.z / v.z); };
  SFVec3f.prototype.dot = function (v) { return this.x * v.x + this.y * v.y + this.z * v.z; };
  SFVec3f.prototype.cross = function (v) {
    return new this.constructor(this.y * v.z - this.z * v.y, this.z * v.x - this.x * v.z, this.x * v.y - this.y * v.x);
  };
  SFVec3f.prototype.norm = function () { return Math.sqrt(this.dot(this)); };
  SFVec3f.prototype.normalize = function () { var l = this.norm(); return l ? this.divide(l) : new this.constructor(0, 0, 0); };
  SFVec3f.prototype.negate = function () { return this.multiply(-1); };
  SFVec3f.prototype.distance = function (v) { return this.subtract(v).norm(); };
  SFVec3f.prototype.lerp = function (v, t) { return this.add(v.subtract(this).multiply(t)); };

  function SFVec4f(x, y, z, w) { this.x = num(x, 0); this.y = num(y, 0); this.z = num(z, 0); this.w = num(w, 0); }
  accessors(SFVec4f.prototype, ['x', 'y', 'z', 'w']);
  SFVec4f.prototype.add = function (v) { return new this.constructor(this.x + v.x, this.y + v.y, this.z + v.z, this.w + v.w); };
  SFVec4f.prototype.subtract = function (v) { return new this.constructor(this.x - v.x, this.y - v.y, this.z - v.z, this.w - v.w); };
  SFVec4f.prototype.multiply = function (s) { return new this.constructor(this.x * s, this.y * s, this.z * s, this.w * s); };
  SFVec4f.prototype.divide = function (s) { return this.multiply(1 / s); };
  SFVec4f.prototype.dot = function (v) { return this.x * v.x + this.y * v.y + this.z * v.z + this.w * v.w; };
  SFVec4f.prototype.norm = function () { return Math.sqrt(this.dot(this)); };
  SFVec4f.prototype.normalize = function () { var l = this.norm(); return l ? this.divide(l) : new this.constructor(0, 0, 0, 0); };
  SFVec4f.prototype.negate = function () { return this.multiply(-1); };

  // 19777-1's length() is the norm.
  [SFVec2f, SFVec3f, SFVec4f].forEach(function (T) { T.prototype.length = function () { return this.norm(); }; });

  function SFColor(r, g, b) { this.r = num(r, 0); this.g = num(g, 0); this.b = num(b, 0); }
  accessors(SFColor.prototype, ['r', 'g', 'b']);
  SFColor.prototype.getHSV = function () {  // h in radians [0, 2 pi), s and v in [0, 1], as X_ITE
    var r = this.r, g = this.g, b = this.b, max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min, h = 0;
    if (d > 0) {
      if (max === r) h = (g - b) / d; else if (max === g) h = 2 + (b - r) / d; else h = 4 + (r - g) / d;
      h *= Math.PI / 3;
      if (h < 0) h += 2 * Math.PI;
    }
    return [h, max ? d / max : 0, max];
  };
  SFColor.prototype.setHSV = function (h, s, v) {
    h = ((h % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI) / (Math.PI / 3);
    var i = Math.floor(h), f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    var c = [[v, t, p], [q, v, p], [p, v, t], [p, q, v], [t, p, v], [v, p, q]][i % 6];
    this.r = c[0]; this.g = c[1]; this.b = c[2];
  };
  SFColor.prototype.lerp = function (c, t) {
    return new SFColor(this.r + (c.r - this.r) * t, this.g + (c.g - this.g) * t, this.b + (c.b - this.b) * t);
  };

  function SFColorRGBA(r, g, b, a) { this.r = num(r, 0); this.g = num(g, 0); this.b = num(b, 0); this.a = num(a, 0); }
  accessors(SFColorRGBA.prototype, ['r', 'g', 'b', 'a']);

  // SFRotation(x, y, z, angle), (axis, angle), (fromVector, toVector); angle in radians.
  function SFRotation(a, b, c, d) {
    if (a instanceof SFVec3f && b instanceof SFVec3f) {
      var from = a.normalize(), to = b.normalize(), axis = from.cross(to), cos = Math.max(-1, Math.min(1, from.dot(to)));
      if (axis.norm() < 1e-9) {  // parallel: any axis normal to `from` for the half turn
        axis = Math.abs(from.x) < 0.9 ? from.cross(new SFVec3f(1, 0, 0)) : from.cross(new SFVec3f(0, 1, 0));
        if (cos > 0) axis = new SFVec3f(0, 0, 1);
      }
      axis = axis.normalize();
      this.x = axis.x; this.y = axis.y; this.z = axis.z; this.angle = Math.acos(cos);
    } else if (a instanceof SFVec3f) {
      this.x = a.x; this.y = a.y; this.z = a.z; this.angle = num(b, 0);
    } else {
      this.x = num(a, 0); this.y = num(b, 0); this.z = num(c, 1); this.angle = num(d, 0);
    }
  }
  accessors(SFRotation.prototype, ['x', 'y', 'z', 'angle']);
  function quat(r) {  // [x, y, z, w]
    var l = Math.sqrt(r.x * r.x + r.y * r.y + r.z * r.z), s = l ? Math.sin(r.angle / 2) / l : 0;
    return [r.x * s, r.y * s, r.z * s, Math.cos(r.angle / 2)];
  }
  function fromQuat(q) {
    var l = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) || 1;
    var w = Math.max(-1, Math.min(1, q[3] / l)), s = Math.sqrt(1 - w * w);
    return s < 1e-9 ? new SFRotation(0, 0, 1, 0) : new SFRotation(q[0] / l / s, q[1] / l / s, q[2] / l / s, 2 * Math.acos(w));
  }
  function qmul(a, b) {
    return [a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1], a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
  }
  SFRotation.prototype.getAxis = function () { return new SFVec3f(this.x, this.y, this.z); };
  SFRotation.prototype.setAxis = function (v) { this.x = v.x; this.y = v.y; this.z = v.z; };
  SFRotation.prototype.inverse = function () { return new SFRotation(this.x, this.y, this.z, -this.angle); };
  // this * r: r first, then this (X3D's order, as X_ITE).
  SFRotation.prototype.multiply = function (r) { return fromQuat(qmul(quat(r), quat(this))); };
  SFRotation.prototype.multVec = function (v) {
    var q = quat(this), p = qmul(qmul(q, [v.x, v.y, v.z, 0]), [-q[0], -q[1], -q[2], q[3]]);
    return new SFVec3f(p[0], p[1], p[2]);
  };
  SFRotation.prototype.slerp = function (r, t) {
    var a = quat(this), b = quat(r), cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (cos < 0) { b = b.map(function (v) { return -v; }); cos = -cos; }
    var ka = 1 - t, kb = t;
    if (cos < 0.9999) { var o = Math.acos(cos), s = Math.sin(o); ka = Math.sin((1 - t) * o) / s; kb = Math.sin(t * o) / s; }
    return fromQuat([ka * a[0] + kb * b[0], ka * a[1] + kb * b[1], ka * a[2] + kb * b[2], ka * a[3] + kb * b[3]]);
  };

  // SFMatrix3f and SFMatrix4f (19777-1, 7.6.9-10): n x n numbers, row by row, indexed flat
  // (m[0] ... m[15]) and as rows (m.row(i)[j]). X3D multiplies row vectors from the left, so
  // a 4x4's translation is in its last row; multVecMatrix(v) is v * M, multMatrixVec(v) M * v.
  function matrixType(n) {
    function M() {
      this.m = [];
      for (var i = 0; i < n * n; ++i) this.m.push(arguments.length ? num(arguments[i], 0) : (i % (n + 1) === 0 ? 1 : 0));
    }
    for (var k = 0; k < n * n; ++k)
      (function (k) {
        Object.defineProperty(M.prototype, String(k), {
          get: function () { return this.m[k]; },
          set: function (v) { this.m[k] = Number(v); }
        });
      })(k);
    function make(m) { var r = new M(); r.m = m; return r; }
    M.prototype.row = function (i) { return this.m.slice(i * n, i * n + n); };
    M.prototype.toString = function () { return this.m.join(' '); };
    M.prototype.equals = function (o) {
      if (!o || !o.m) return false;
      for (var i = 0; i < n * n; ++i) if (o.m[i] !== this.m[i]) return false;
      return true;
    };
    M.prototype.transpose = function () {
      var r = [];
      for (var i = 0; i < n; ++i) for (var j = 0; j < n; ++j) r.push(this.m[j * n + i]);
      return make(r);
    };
    function product(a, b) {  // a * b
      var r = [];
      for (var i = 0; i < n; ++i)
        for (var j = 0; j < n; ++j) {
          var s = 0;
          for (var k = 0; k < n; ++k) s += a[i * n + k] * b[k * n + j];
          r.push(s);
        }
      return r;
    }
    M.prototype.multRight = function (o) { return make(product(this.m, o.m)); };  // this * o
    M.prototype.multLeft = function (o) { return make(product(o.m, this.m)); };   // o * this
    M.prototype.inverse = function () {  // Gauss-Jordan with partial pivoting
      var a = this.m.slice(), r = new M().m;
      for (var c = 0; c < n; ++c) {
        var p = c;
        for (var i = c + 1; i < n; ++i) if (Math.abs(a[i * n + c]) > Math.abs(a[p * n + c])) p = i;
        if (a[p * n + c] === 0) throw new RangeError('the matrix has no inverse');
        for (var j = 0; j < n; ++j) {
          var t = a[c * n + j]; a[c * n + j] = a[p * n + j]; a[p * n + j] = t;
          t = r[c * n + j]; r[c * n + j] = r[p * n + j]; r[p * n + j] = t;
        }
        var d = a[c * n + c];
        for (j = 0; j < n; ++j) { a[c * n + j] /= d; r[c * n + j] /= d; }
        for (i = 0; i < n; ++i) {
          if (i === c) continue;
          var f = a[i * n + c];
          for (j = 0; j < n; ++j) { a[i * n + j] -= f * a[c * n + j]; r[i * n + j] -= f * r[c * n + j]; }
        }
      }
      return make(r);
    };
    // A point (w 1) or a direction (w 0) through the matrix, as a row (v * M) or a column (M * v).
    function apply(m, v, w, row, Vec) {
      var x = [v.x, v.y, n === 4 ? v.z : w], out = [], k = n - 1;
      if (n === 4) x.push(w);
      for (var i = 0; i < n; ++i) {
        var s = 0;
        for (var j = 0; j < n; ++j) s += (row ? m[j * n + i] : m[i * n + j]) * x[j];
        out.push(s);
      }
      var h = w && out[k] ? out[k] : 1;
      return n === 4 ? new Vec(out[0] / h, out[1] / h, out[2] / h) : new Vec(out[0] / h, out[1] / h);
    }
    var Vec = n === 4 ? SFVec3f : SFVec2f;
    M.prototype.multVecMatrix = function (v) { return apply(this.m, v, 1, true, Vec); };
    M.prototype.multMatrixVec = function (v) { return apply(this.m, v, 1, false, Vec); };
    M.prototype.multDirMatrix = function (v) { return apply(this.m, v, 0, true, Vec); };
    M.prototype.multMatrixDir = function (v) { return apply(this.m, v, 0, false, Vec); };
    return M;
  }
  var SFMatrix3f = matrixType(3), SFMatrix4f = matrixType(4);
  function rotationRows(r) {  // the 3x3 of an SFRotation for row vectors
    var x = r.getAxis().normalize(), c = Math.cos(r.angle), s = Math.sin(r.angle), t = 1 - c;
    if (!x.norm()) return [1, 0, 0, 0, 1, 0, 0, 0, 1];
    return [t * x.x * x.x + c, t * x.x * x.y + s * x.z, t * x.x * x.z - s * x.y,
            t * x.x * x.y - s * x.z, t * x.y * x.y + c, t * x.y * x.z + s * x.x,
            t * x.x * x.z + s * x.y, t * x.y * x.z - s * x.x, t * x.z * x.z + c];
  }
  function affine(r3, t) {  // a 4x4 of a 3x3 and a translation
    return [r3[0], r3[1], r3[2], 0, r3[3], r3[4], r3[5], 0, r3[6], r3[7], r3[8], 0, t.x, t.y, t.z, 1];
  }
  // M = -C * -SR * S * SR * R * C * T for row vectors: X3D's Transform (10.4.4) read from the left.
  SFMatrix4f.prototype.setTransform = function (translation, rotation, scale, scaleOrientation, center) {
    var I = new SFMatrix4f(), zero = new SFVec3f();
    function of(m) { var r = new SFMatrix4f(); r.m = m; return r; }
    var T = of(affine([1, 0, 0, 0, 1, 0, 0, 0, 1], translation || zero));
    var C = of(affine([1, 0, 0, 0, 1, 0, 0, 0, 1], center || zero));
    var Cn = of(affine([1, 0, 0, 0, 1, 0, 0, 0, 1], (center || zero).negate()));
    var R = rotation ? of(affine(rotationRows(rotation), zero)) : I;
    var SR = scaleOrientation ? of(affine(rotationRows(scaleOrientation), zero)) : I;
    var s = scale || new SFVec3f(1, 1, 1), S = of(affine([s.x, 0, 0, 0, s.y, 0, 0, 0, s.z], zero));
    this.m = Cn.multRight(SR.transpose()).multRight(S).multRight(SR).multRight(R).multRight(C).multRight(T).m;
  };
  // The translation, rotation and scale of a matrix without shear, into the objects given.
  SFMatrix4f.prototype.getTransform = function (translation, rotation, scale) {
    var m = this.m, rows = [0, 1, 2].map(function (i) { return new SFVec3f(m[i * 4], m[i * 4 + 1], m[i * 4 + 2]); });
    var k = [rows[0].norm(), rows[1].norm(), rows[2].norm()];
    if (translation) { translation.x = m[12]; translation.y = m[13]; translation.z = m[14]; }
    if (scale) { scale.x = k[0]; scale.y = k[1]; scale.z = k[2]; }
    if (rotation) {
      var u = rows.map(function (r, i) { return k[i] ? r.divide(k[i]) : r; });
      // The quaternion of the row-vector rotation (its transpose is the column-vector one).
      var a = [u[0].x, u[1].x, u[2].x, u[0].y, u[1].y, u[2].y, u[0].z, u[1].z, u[2].z], tr = a[0] + a[4] + a[8], q;
      if (tr > 0) { var s = Math.sqrt(tr + 1) * 2; q = [(a[7] - a[5]) / s, (a[2] - a[6]) / s, (a[3] - a[1]) / s, s / 4]; }
      else if (a[0] > a[4] && a[0] > a[8]) { s = Math.sqrt(1 + a[0] - a[4] - a[8]) * 2; q = [s / 4, (a[1] + a[3]) / s, (a[2] + a[6]) / s, (a[7] - a[5]) / s]; }
      else if (a[4] > a[8]) { s = Math.sqrt(1 + a[4] - a[0] - a[8]) * 2; q = [(a[1] + a[3]) / s, s / 4, (a[5] + a[7]) / s, (a[2] - a[6]) / s]; }
      else { s = Math.sqrt(1 + a[8] - a[0] - a[4]) * 2; q = [(a[2] + a[6]) / s, (a[5] + a[7]) / s, s / 4, (a[3] - a[1]) / s]; }
      var r = fromQuat(q);
      rotation.x = r.x; rotation.y = r.y; rotation.z = r.z; rotation.angle = r.angle;
    }
  };

  // SFImage (19777-1, 7.6.8): width x height pixels of comp components, each pixel one number
  // (0xRRGGBB for comp 3), in an MFInt32.
  function SFImage(width, height, comp, array) {
    this.width = num(width, 0); this.height = num(height, 0); this.comp = num(comp, 0);
    var pixels = array ? Array.prototype.slice.call(array) : [];
    while (pixels.length < this.width * this.height) pixels.push(0);
    this.array = global.MFInt32(pixels);
  }
  SFImage.prototype.toString = function () {
    return [this.width, this.height, this.comp].concat(Array.prototype.slice.call(this.array)).join(' ');
  };
  SFImage.prototype.equals = function (o) {
    return !!o && o.width === this.width && o.height === this.height && o.comp === this.comp && this.array.equals(o.array);
  };
  global.SFMatrix3f = SFMatrix3f; global.SFMatrix4f = SFMatrix4f; global.SFImage = SFImage;
  global.SFMatrix3d = SFMatrix3f; global.SFMatrix4d = SFMatrix4f;
  global.VrmlMatrix = SFMatrix4f;  // the VRML 97 binding's name (ISO/IEC 14772-1, C.6.10)

  global.SFVec2f = SFVec2f; global.SFVec3f = SFVec3f; global.SFVec4f = SFVec4f;
  global.SFVec2d = SFVec2f; global.SFVec3d = SFVec3f; global.SFVec4d = SFVec4f;
  global.SFColor = SFColor; global.SFColorRGBA = SFColorRGBA; global.SFRotation = SFRotation;

  // Each SF type's equals(), as 19777-1 gives it.
  [SFVec2f, SFVec3f, SFVec4f, SFColor, SFColorRGBA, SFRotation].forEach(function (T) {
    T.prototype.equals = function (o) {
      for (var i = 0; this[i] !== undefined; ++i) if (!o || o[i] !== this[i]) return false;
      return true;
    };
  });

  // The MF types are arrays (length, indexing, the Array methods) that grow as 19777-1 says:
  // an element read or written past the end first fills the array with the type's default
  // values, so that a[i][0] = x works on a new array. new MFVec3f(a, b) or new MFVec3f([a, b]).
  function zero() { return 0; }
  var elementDefault = {
    MFBool: function () { return false; }, MFInt32: zero, MFFloat: zero, MFDouble: zero, MFTime: zero,
    MFString: function () { return ''; }, MFNode: function () { return null; },
    MFVec2f: function () { return new SFVec2f(); }, MFVec3f: function () { return new SFVec3f(); },
    MFVec4f: function () { return new SFVec4f(); }, MFColor: function () { return new SFColor(); },
    MFColorRGBA: function () { return new SFColorRGBA(); }, MFRotation: function () { return new SFRotation(); },
    MFImage: function () { return new SFImage(); },
    MFMatrix3f: function () { return new SFMatrix3f(); }, MFMatrix4f: function () { return new SFMatrix4f(); }
  };
  elementDefault.MFMatrix3d = elementDefault.MFMatrix3f; elementDefault.MFMatrix4d = elementDefault.MFMatrix4f;
  elementDefault.MFVec2d = elementDefault.MFVec2f; elementDefault.MFVec3d = elementDefault.MFVec3f;
  elementDefault.MFVec4d = elementDefault.MFVec4f;
  var kMaxGrowth = 1 << 24;  // an index this far past the end is an error, not 16M elements
  function grow(target, size, make) {
    if (size > target.length + kMaxGrowth) throw new RangeError('index ' + (size - 1) + ' is far past the end (' + target.length + ')');
    while (target.length < size) target.push(make());
  }
  function equalArrays(o) {
    if (!o || o.length !== this.length) return false;
    for (var i = 0; i < this.length; ++i) {
      var a = this[i], b = o[i];
      if (a && typeof a.equals === 'function' ? !a.equals(b) : a !== b) return false;
    }
    return true;
  }
  // A trap's key as an index (duktape gives array indices as numbers, other keys as strings
  // or symbols); NaN when it is none.
  function index(key) { return typeof key === 'number' ? key : typeof key === 'string' ? Number(key) : NaN; }
  function mf(name, array) {
    var make = elementDefault[name];
    Object.defineProperty(array, 'equals', { value: equalArrays });
    return new Proxy(array, {
      get: function (target, key) {
        var i = index(key);
        if (i >= target.length && i % 1 === 0) grow(target, i + 1, make);
        return target[key];
      },
      set: function (target, key, value) {
        var i = index(key);
        if (key === 'length' && value > target.length) grow(target, Number(value), make);
        else if (i >= target.length && i % 1 === 0) grow(target, i, make);
        target[key] = value;
        return true;
      }
    });
  }
  Object.keys(elementDefault).forEach(function (name) {
    global[name] = function () {
      var a = arguments.length === 1 && Array.isArray(arguments[0]) ? arguments[0].slice() : Array.prototype.slice.call(arguments);
      return mf(name, a);
    };
  });
  // new SFNode(text) (19777-1, 7.5.3): the first node of the text, in any encoding vkx3d reads.
  global.SFNode = function SFNode(text) {
    var nodes = Browser.createVrmlFromString(String(text));
    if (nodes.length === 0) throw new Error('new SFNode: the text holds no node');
    return nodes[0];
  };
  global.SFNode.prototype.toXMLString = function () { return store.nodeXml(this.__id); };

  // What script_runtime.cpp reaches: the fields' values and which were assigned, and the
  // nodes of SFNode fields, whose fields are read and set through store.read and store.write
  // (native). A node field's object read in a call is kept for that call (store.cache), so that
  // t.translation.x = 1 changes what t.translation gives, and is sent when the call returns.
  var store = { values: {}, dirty: {}, cache: {}, cacheable: false, mf: mf };
  Object.defineProperty(global, '__vkx3d', { value: store });
  store.define = function (name) {
    Object.defineProperty(global, name, {
      get: function () { return store.values[name]; },
      set: function (v) { store.values[name] = v; store.dirty[name] = true; }
    });
  };
  store.node = function (id, typeName, names) {
    var node = Object.create(global.SFNode.prototype);
    Object.defineProperty(node, '__id', { value: id });
    Object.defineProperty(node, 'getNodeName', { value: function () { return store.nodeName(id); } });
    Object.defineProperty(node, 'getTypeName', { value: function () { return typeName; } });
    Object.defineProperty(node, 'toString', { value: function () { return typeName + ' { }'; } });
    Object.defineProperty(node, 'equals', { value: function (o) { return !!o && o.__id === id; } });
    names.forEach(function (name) {
      var key = id + '.' + name;
      Object.defineProperty(node, name, {
        enumerable: true,
        get: function () {
          if (Object.prototype.hasOwnProperty.call(store.cache, key)) return store.cache[key];
          var v = store.read(id, name);
          if (store.cacheable) store.cache[key] = v;
          return v;
        },
        set: function (v) { delete store.cache[key]; store.write(id, name, v); }
      });
    });
    return node;
  };
})(this);
)js";

}  // namespace scene::detail
