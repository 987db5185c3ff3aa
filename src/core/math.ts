// Elementary functions with the same bits in every JavaScript engine (docs/MODEL.md §7.3).
//
// The language leaves Math.sin, Math.exp and the rest "implementation-approximated", and engines
// differ: Chromium 156 and Node 20 disagree on 3–25 % of the results of sin, cos, atan2 and exp
// over ordinary inputs (measured; `npm run test:e2e` checks the page against Node). Every run,
// preset and link of this project was made in Node 20, whose V8 computes these functions with
// fdlibm (Sun's freely distributable libm, as FreeBSD's msun keeps it; pow in V8's own variant of
// it). This module carries out the same algorithms in plain double arithmetic, which JavaScript
// fixes to the bit, so a walk replays alike in Node and in any browser. Tests check each function
// against Node 20's own Math over 150,000 inputs each, and against values recorded from it on any engine.
// Math.sqrt, Math.abs, Math.floor and the like are exact everywhere and stay as they are.
//
// The algorithms and their coefficients are fdlibm's:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify, and
//   distribute this software is freely granted, provided that this notice is preserved.

// ---- The two 32-bit halves of a double (little-endian, as every engine's typed arrays here).

const word = new Float64Array(1);
const signedHalves = new Int32Array(word.buffer);
const halves = new Uint32Array(word.buffer);

/** The sign, exponent and top 20 fraction bits of x, as a signed 32-bit integer. */
function highWord(x: number): number {
  word[0] = x;
  return signedHalves[1]!;
}

/** The low 32 fraction bits of x, unsigned. */
function lowWord(x: number): number {
  word[0] = x;
  return halves[0]!;
}

/** The double whose halves are `high` (any 32-bit integer) and `low` (unsigned). */
function fromWords(high: number, low: number): number {
  signedHalves[1] = high;
  halves[0] = low;
  return word[0]!;
}

/** x with its high half replaced. */
function withHighWord(x: number, high: number): number {
  word[0] = x;
  signedHalves[1] = high;
  return word[0]!;
}

const TWO_1023 = fromWords(0x7fe00000, 0);
const TWO_MINUS1022 = fromWords(0x00100000, 0);

/** x · 2^n, as C's scalbn for a normal result (the reduction's scalings stay within those). */
function scaleByPowerOfTwo(x: number, n: number): number {
  let y = x;
  let k = n;
  while (k > 1023) {
    y *= TWO_1023;
    k -= 1023;
  }
  while (k < -1022) {
    y *= TWO_MINUS1022;
    k += 1022;
  }
  return y * fromWords((k + 1023) << 20, 0);
}

// Speed. An engine boxes each double passed to or returned from a call it does not inline (an
// allocation a call), and it inlines only so much code into one caller. So sin, cos and sinCos are
// a few lines that pass the argument and the results through `io` to one function that computes
// both (too large to inline, and with nothing to box); exp, atan and atan2 are kept small enough to
// inline, their rare cases apart. Measured against the engine's Math, the evaluator does 1.5 % more
// instructions for type 3 and 4.9 % for type 5 (its 36 sines and cosines a step; docs/MODEL.md §7.3).
const io = new Float64Array(2);

// ---- sin and cos: reduction to [−π/4, π/4], then a polynomial.

const S1 = -0.16666666666666632;
const S2 = 0.00833333333332249;
const S3 = -0.0001984126982985795;
const S4 = 0.0000027557313707070068;
const S5 = -2.5050760253406863e-8;
const S6 = 1.58969099521155e-10;

// fdlibm's tests on the high word, as magnitudes: high word < h ⇔ |x| < the double of high word h.
/** 2^-27: below it sin x = x and cos x = 1 to the bit. */
const TWO_MINUS27 = fromWords(0x3e400000, 0);
/** Just above 0.3 (high word 0x3fd33333) and 0.78125 (0x3fe90000). */
const COS_SPLIT = fromWords(0x3fd33334, 0);
const COS_QX_FIXED = fromWords(0x3fe90001, 0);
/** Just above π/4, 3π/4 and 2^19·π/2 (high words 0x3fe921fb, 0x4002d97b, 0x413921fb). */
const PIO4_BOUND = fromWords(0x3fe921fc, 0);
const THREE_PIO4_BOUND = fromWords(0x4002d97c, 0);
const MEDIUM_BOUND = fromWords(0x413921fc, 0);

const C1 = 0.0416666666666666;
const C2 = -0.001388888888887411;
const C3 = 0.00002480158728947673;
const C4 = -2.7557314351390663e-7;
const C5 = 2.087572321298175e-9;
const C6 = -1.1359647557788195e-11;

const INV_PIO2 = 0.6366197723675814; // 53 bits of 2/π
const PIO2_1 = 1.5707963267341256; // the first 33 bits of π/2
const PIO2_1T = 6.077100506506192e-11; // π/2 − PIO2_1
const PIO2_2 = 6.077100506303966e-11; // the next 33 bits
const PIO2_2T = 2.0222662487959506e-21; // π/2 − (PIO2_1 + PIO2_2)
const PIO2_3 = 2.0222662487111665e-21; // the next 33 bits
const PIO2_3T = 8.4784276603689e-32; // π/2 − (PIO2_1 + PIO2_2 + PIO2_3)
/** The doubles with π/2's high word, 0x3ff921fb: from the first up to the next. */
const PIO2_HIGH_FIRST = fromWords(0x3ff921fb, 0);
const PIO2_HIGH_NEXT = fromWords(0x3ff921fc, 0);

/** High words of n·π/2 for n = 1..32: arguments this close to one need the longer π/2. */
const MULTIPLES_OF_PIO2_HIGH = [
  0x3ff921fb, 0x400921fb, 0x4012d97c, 0x401921fb, 0x401f6a7a, 0x4022d97c, 0x4025fdbb, 0x402921fb, 0x402c463a, 0x402f6a7a,
  0x4031475c, 0x4032d97c, 0x40346b9c, 0x4035fdbb, 0x40378fdb, 0x403921fb, 0x403ab41b, 0x403c463a, 0x403dd85a, 0x403f6a7a,
  0x40407e4c, 0x4041475c, 0x4042106c, 0x4042d97c, 0x4043a28c, 0x40446b9c, 0x404534ac, 0x4045fdbb, 0x4046c6cb, 0x40478fdb,
  0x404858eb, 0x404921fb,
];

/** The reductions' results, head and tail: x − n·π/2 = reduced[0] + reduced[1] (through an array,
 *  as `io`). */
const reduced = new Float64Array(2);

/** Reduces x (π/4 < |x| < 3π/4) by π/2: returns n = ±1 with x − n·π/2 in reduced. */
function reduceNearPio2(x: number, t: number): number {
  const sign = x > 0 ? 1 : -1;
  let z = x - sign * PIO2_1;
  let head: number;
  if (t < PIO2_HIGH_FIRST || t >= PIO2_HIGH_NEXT) {
    head = z - sign * PIO2_1T;
    reduced[1] = z - head - sign * PIO2_1T;
  } else {
    // Near π/2 (its high word): 33 + 33 + 53 bits of π/2.
    z -= sign * PIO2_2;
    head = z - sign * PIO2_2T;
    reduced[1] = z - head - sign * PIO2_2T;
  }
  reduced[0] = head;
  return sign;
}

/** The medium reduction's second and third rounds, with 33 + 33 + 53 and then 33·3 + 53 bits of
 *  π/2, when the first cancelled more than 16 bits: r = |x| − n·PIO2_1 in reduced[0], head and
 *  tail out; `exponent` is |x|'s biased exponent. */
function reduceFurther(n: number, exponent: number): void {
  let r = reduced[0]!;
  let u = r;
  let w = n * PIO2_2;
  r = u - w;
  w = n * PIO2_2T - (u - r - w);
  let head = r - w;
  if (exponent - ((highWord(head) >> 20) & 0x7ff) > 49) {
    u = r;
    w = n * PIO2_3;
    r = u - w;
    w = n * PIO2_3T - (u - r - w);
    head = r - w;
  }
  reduced[0] = head;
  reduced[1] = r - head - w;
}

/** 2/π in 24-bit pieces: piece i is bits 24·i + 1 … 24·i + 24 after the binary point. */
const TWO_OVER_PI = [
  0xa2f983, 0x6e4e44, 0x1529fc, 0x2757d1, 0xf534dd, 0xc0db62, 0x95993c, 0x439041, 0xfe5163, 0xabdebb, 0xc561b7, 0x246e3a,
  0x424dd2, 0xe00649, 0x2eea09, 0xd1921c, 0xfe1deb, 0x1cb129, 0xa73ee8, 0x8235f5, 0x2ebb44, 0x84e99c, 0x7026b4, 0x5f7e41,
  0x3991d6, 0x398353, 0x39f49c, 0x845f8b, 0xbdf928, 0x3b1ff8, 0x97ffde, 0x05980f, 0xef2f11, 0x8b5a0a, 0x6d1f6d, 0x367ecf,
  0x27cb09, 0xb74f46, 0x3f669e, 0x5fea2d, 0x7527ba, 0xc7ebe5, 0xf17b3d, 0x0739f7, 0x8a5292, 0xea6bfb, 0x5fb11f, 0x8d5d08,
  0x560330, 0x46fc7b, 0x6babf0, 0xcfbc20, 0x9af436, 0x1da9e3, 0x91615e, 0xe61b08, 0x659985, 0x5f14a0, 0x68408d, 0xffd880,
  0x4d7327, 0x310606, 0x1556ca, 0x73a8c9, 0x60e27b, 0xc08c6b,
];

/** π/2 in 24-bit pieces, as doubles. */
const PIO2_PIECES = [
  1.570796251296997, 7.549789415861596e-8, 5.390302529957765e-15, 3.282003415807913e-22, 1.270655753080676e-29,
  1.2293330898111133e-36, 2.7337005381646456e-44, 2.1674168387780482e-51,
];

const TWO24 = 1.6777216e7;
const TWO_MINUS24 = 5.9604644775390625e-8;
/** Terms of 2/π the reduction starts with, for a double's 53 bits (fdlibm's jk for its precision 2). */
const INITIAL_TERMS = 4;

/** Reduction of a large finite x (|x| > 2^19·π/2) by π/2, with as many bits of 2/π as it takes
 *  (Payne and Hanek's method, as fdlibm's kernel carries it out). */
function reduceLargeByPio2(x: number): number {
  const hx = highWord(x);
  const ix = hx & 0x7fffffff;
  // |x| as three 24-bit pieces, scaled so that the first is below 2^24; e0 its exponent.
  const e0 = (ix >> 20) - 1046;
  let z = fromWords(ix - (e0 << 20), lowWord(x));
  const pieces = [0, 0, 0];
  for (let i = 0; i < 2; i++) {
    pieces[i] = z | 0;
    z = (z - pieces[i]!) * TWO24;
  }
  pieces[2] = z;
  let count = 3;
  while (pieces[count - 1] === 0) count--;
  const n = reduceWithTwoOverPi(pieces, count, e0);
  if (hx < 0) {
    reduced[0] = -reduced[0]!;
    reduced[1] = -reduced[1]!;
    return -n;
  }
  return n;
}

/** fdlibm's __kernel_rem_pio2 for a double's precision: the pieces of |x| (`count` of them, the
 *  first scaled by 2^e0) times 2/π, keeping the fraction and the integer part's last three bits. */
function reduceWithTwoOverPi(pieces: readonly number[], count: number, e0: number): number {
  const jk = INITIAL_TERMS;
  const jp = jk;
  const jx = count - 1;
  let jv = ((e0 - 3) / 24) | 0;
  if (jv < 0) jv = 0;
  let q0 = e0 - 24 * (jv + 1);
  const f = new Array<number>(20).fill(0);
  const q = new Array<number>(20).fill(0);
  const fq = new Array<number>(20).fill(0);
  const iq = new Array<number>(20).fill(0);
  for (let i = 0, j = jv - jx; i <= jx + jk; i++, j++) f[i] = j < 0 ? 0 : TWO_OVER_PI[j]!;
  for (let i = 0; i <= jk; i++) {
    let fw = 0;
    for (let j = 0; j <= jx; j++) fw += pieces[j]! * f[jx + i - j]!;
    q[i] = fw;
  }
  let jz = jk;
  let z: number;
  let n: number;
  let ih: number;
  for (;;) {
    // Distil q[] into 24-bit integers iq[], lowest term first.
    z = q[jz]!;
    for (let i = 0, j = jz; j > 0; i++, j--) {
      const fw = (TWO_MINUS24 * z) | 0;
      iq[i] = (z - TWO24 * fw) | 0;
      z = q[j - 1]! + fw;
    }
    z = scaleByPowerOfTwo(z, q0);
    z -= 8 * Math.floor(z * 0.125); // the integer part modulo 8
    n = z | 0;
    z -= n;
    ih = 0;
    if (q0 > 0) {
      const i = iq[jz - 1]! >> (24 - q0);
      n += i;
      iq[jz - 1] = iq[jz - 1]! - (i << (24 - q0));
      ih = iq[jz - 1]! >> (23 - q0);
    } else if (q0 === 0) {
      ih = iq[jz - 1]! >> 23;
    } else if (z >= 0.5) {
      ih = 2;
    }
    let carry = 0;
    if (ih > 0) {
      // The fraction is at least ½: take 1 − it, and one more turn.
      n += 1;
      for (let i = 0; i < jz; i++) {
        const j = iq[i]!;
        if (carry === 0) {
          if (j !== 0) {
            carry = 1;
            iq[i] = 0x1000000 - j;
          }
        } else {
          iq[i] = 0xffffff - j;
        }
      }
      if (q0 === 1) iq[jz - 1] = iq[jz - 1]! & 0x7fffff;
      else if (q0 === 2) iq[jz - 1] = iq[jz - 1]! & 0x3fffff;
      if (ih === 2) {
        z = 1 - z;
        if (carry !== 0) z -= scaleByPowerOfTwo(1, q0);
      }
    }
    // All the fraction's bits cancelled so far: take more terms of 2/π and do it again.
    if (z !== 0) break;
    let j = 0;
    for (let i = jz - 1; i >= jk; i--) j |= iq[i]!;
    if (j !== 0) break;
    let k = 1;
    while (iq[jk - k] === 0) k++;
    for (let i = jz + 1; i <= jz + k; i++) {
      f[jx + i] = TWO_OVER_PI[jv + i]!;
      let fw = 0;
      for (let m = 0; m <= jx; m++) fw += pieces[m]! * f[jx + i - m]!;
      q[i] = fw;
    }
    jz += k;
  }
  if (z === 0) {
    jz -= 1;
    q0 -= 24;
    while (iq[jz] === 0) {
      jz--;
      q0 -= 24;
    }
  } else {
    z = scaleByPowerOfTwo(z, -q0);
    if (z >= TWO24) {
      const fw = (TWO_MINUS24 * z) | 0;
      iq[jz] = (z - TWO24 * fw) | 0;
      jz += 1;
      q0 += 24;
      iq[jz] = fw;
    } else {
      iq[jz] = z | 0;
    }
  }
  let fw = scaleByPowerOfTwo(1, q0);
  for (let i = jz; i >= 0; i--) {
    q[i] = fw * iq[i]!;
    fw *= TWO_MINUS24;
  }
  for (let i = jz; i >= 0; i--) {
    let sum = 0;
    for (let k = 0; k <= jp && k <= jz - i; k++) sum += PIO2_PIECES[k]! * q[i + k]!;
    fq[jz - i] = sum;
  }
  let sum = 0;
  for (let i = jz; i >= 0; i--) sum += fq[i]!;
  reduced[0] = ih === 0 ? sum : -sum;
  sum = fq[0]! - sum;
  for (let i = 1; i <= jz; i++) sum += fq[i]!;
  reduced[1] = ih === 0 ? sum : -sum;
  return n & 7;
}

/** sin and cos of io[0], from one reduction: sin into io[0] unless `which` is COS, cos into io[1]
 *  unless it is SIN. One function with fdlibm's kernels written into it, too large for an engine
 *  to inline into its callers: so it is called, with nothing to box (see `io`). */
function sinAndCos(which: number): void {
  const x = io[0]!;
  const t = Math.abs(x);
  // x − n·π/2 = head + tail, |head| ≲ π/4; quadrant = n mod 4.
  let head = x;
  let tail = 0;
  let quadrant = 0;
  let hasTail = false;
  if (!(t < PIO4_BOUND)) {
    if (!(t < Infinity)) {
      // NaN or ±∞
      io[0] = x - x;
      io[1] = x - x;
      return;
    }
    hasTail = true;
    if (t >= THREE_PIO4_BOUND && t < MEDIUM_BOUND) {
      // |x| ≲ 2^19·π/2: n·π/2 subtracted with 33 + 53 bits of π/2, unless that cancels too many bits.
      const n = (t * INV_PIO2 + 0.5) | 0;
      const r = t - n * PIO2_1;
      const w = n * PIO2_1T;
      head = r - w;
      const ix = highWord(x) & 0x7fffffff;
      if ((n < 32 && ix !== MULTIPLES_OF_PIO2_HIGH[n - 1]) || (ix >> 20) - ((highWord(head) >> 20) & 0x7ff) <= 16) {
        tail = r - head - w;
      } else {
        reduced[0] = r;
        reduceFurther(n, ix >> 20);
        head = reduced[0]!;
        tail = reduced[1]!;
      }
      if (x < 0) {
        head = -head;
        tail = -tail;
        quadrant = -n & 3;
      } else {
        quadrant = n & 3;
      }
    } else {
      quadrant = (t < THREE_PIO4_BOUND ? reduceNearPio2(x, t) : reduceLargeByPio2(x)) & 3;
      head = reduced[0]!;
      tail = reduced[1]!;
    }
  }
  const small = Math.abs(head) < TWO_MINUS27;
  const z = head * head;
  // sin takes the sine kernel in even quadrants and the cosine kernel in odd ones; cos the other.
  const even = (quadrant & 1) === 0;
  // The sine kernel: sin(head + tail).
  let sinPart = head;
  if (!small && (which === BOTH || even === (which === SIN))) {
    const v = z * head;
    const r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    sinPart = hasTail ? head - (z * (0.5 * tail - v * r) - tail - v * S1) : head + v * (S1 + z * r);
  }
  // The cosine kernel: cos(head + tail), 1 − head²/2 split in two exact parts above 0.3.
  let cosPart = 1;
  if (!small && (which === BOTH || even === (which === COS))) {
    const r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    const ah = Math.abs(head);
    if (ah < COS_SPLIT) {
      cosPart = 1 - (0.5 * z - (z * r - head * tail));
    } else {
      const qx = ah >= COS_QX_FIXED ? 0.28125 : fromWords((highWord(head) & 0x7fffffff) - 0x00200000, 0);
      cosPart = 1 - qx - (0.5 * z - qx - (z * r - head * tail));
    }
  }
  if (which !== COS) io[0] = quadrant === 0 ? sinPart : quadrant === 1 ? cosPart : quadrant === 2 ? -sinPart : -cosPart;
  if (which !== SIN) io[1] = quadrant === 0 ? cosPart : quadrant === 1 ? -sinPart : quadrant === 2 ? -cosPart : sinPart;
}

const SIN = 0;
const COS = 1;
const BOTH = 2;

/** sin(x), as fdlibm computes it. */
export function sin(x: number): number {
  io[0] = x;
  sinAndCos(SIN);
  return io[0]!;
}

/** cos(x), as fdlibm computes it. */
export function cos(x: number): number {
  io[0] = x;
  sinAndCos(COS);
  return io[1]!;
}

/** sin(x) into out[0] and cos(x) into out[1], the same bits as sin and cos, from one reduction. */
export function sinCos(x: number, out: Float64Array): void {
  io[0] = x;
  sinAndCos(BOTH);
  out[0] = io[0]!;
  out[1] = io[1]!;
}

// ---- exp: x = k·ln2 + r, then a rational approximation of exp(r).

const EXP_OVERFLOW = 709.782712893384;
const EXP_UNDERFLOW = -745.1332191019411;
const LN2_HI = 0.6931471803691238;
const LN2_LO = 1.9082149292705877e-10;
const INV_LN2 = Math.LOG2E;
const P1 = 0.16666666666666602;
const P2 = -0.0027777777777015593;
const P3 = 0.00006613756321437934;
const P4 = -0.0000016533902205465252;
const P5 = 4.1381367970572385e-8;
const TWO_MINUS1000 = fromWords((1023 - 1000) << 20, 0);

// fdlibm's tests on x's high word, as magnitudes (see TWO_MINUS27): an engine inlines a function
// only below a size, and a call it does not inline boxes each double it passes or returns.
/** |x| from which e^x is not finite or may overflow or underflow: high word 0x40862e42. */
const EXP_LARGE = fromWords(0x40862e42, 0);
/** Above ln2/2 (high word 0x3fd62e42), x is reduced; below 1.5·ln2 (0x3ff0a2b2), by one ln2. */
const EXP_REDUCE = fromWords(0x3fd62e43, 0);
const EXP_ONE_LN2 = fromWords(0x3ff0a2b2, 0);
/** 2^-28: below it e^x = 1 + x to the bit. */
const TWO_MINUS28 = fromWords(0x3e300000, 0);

/** e^x, as fdlibm computes it. */
export function exp(x: number): number {
  const ax = Math.abs(x);
  if (!(ax < EXP_LARGE)) {
    // |x| ≥ 709.78…: not finite, or it overflows or underflows.
    if (Number.isNaN(x)) return x + x; // NaN
    if (x > EXP_OVERFLOW) return Infinity;
    if (x < EXP_UNDERFLOW) return 0;
  }
  let hi = 0;
  let lo = 0;
  let k = 0;
  let r = x;
  if (ax >= EXP_REDUCE) {
    if (ax < EXP_ONE_LN2) {
      // k = ±1. V8 gives e itself for x = 1, where this reduction's last bit is off.
      if (x === 1) return Math.E;
      k = x < 0 ? -1 : 1;
      hi = x - k * LN2_HI;
      lo = k * LN2_LO;
    } else {
      k = (INV_LN2 * x + (x < 0 ? -0.5 : 0.5)) | 0;
      hi = x - k * LN2_HI; // exact
      lo = k * LN2_LO;
    }
    r = hi - lo;
  } else if (ax < TWO_MINUS28) {
    return 1 + x;
  }
  const t = r * r;
  const c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
  if (k === 0) return 1 - ((r * c) / (c - 2) - r);
  const y = 1 - (lo - (r * c) / (2 - c) - hi);
  if (k >= -1021 && k < 1024) return y * fromWords(0x3ff00000 + (k << 20), 0);
  return scaleToExtreme(y, k);
}

/** y·2^k for k = 1024 or below −1021, in two steps as fdlibm's exp (kept apart: exp stays small
 *  enough to inline, see `io`). */
function scaleToExtreme(y: number, k: number): number {
  if (k === 1024) return y * 2 * TWO_1023;
  return y * fromWords(0x3ff00000 + ((k + 1000) << 20), 0) * TWO_MINUS1000;
}

// ---- log: x = 2^k·(1 + f), then a rational approximation of log(1 + f).

const TWO54 = 1.8014398509481984e16;
const LG1 = 0.6666666666666735;
const LG2 = 0.3999999999940942;
const LG3 = 0.2857142874366239;
const LG4 = 0.22222198432149784;
const LG5 = 0.1818357216161805;
const LG6 = 0.15313837699209373;
const LG7 = 0.14798198605116586;

/** The natural logarithm of x, as fdlibm computes it. */
export function log(x: number): number {
  let hx = highWord(x);
  const lx = lowWord(x);
  let k = 0;
  let v = x;
  if (hx < 0x00100000) {
    // x < 2^-1022: zero, negative or subnormal.
    if (((hx & 0x7fffffff) | lx) === 0) return -Infinity;
    if (hx < 0) return NaN;
    k -= 54;
    v *= TWO54;
    hx = highWord(v);
  }
  if (hx >= 0x7ff00000) return v + v; // +∞ or NaN
  k += (hx >> 20) - 1023;
  hx &= 0x000fffff;
  const i = (hx + 0x95f64) & 0x100000;
  v = withHighWord(v, hx | (i ^ 0x3ff00000)); // normalised to [√2/2, √2)
  k += i >> 20;
  const f = v - 1;
  if ((0x000fffff & (2 + hx)) < 3) {
    // −2^-20 ≤ f < 2^-20
    if (f === 0) return k === 0 ? 0 : k * LN2_HI + k * LN2_LO;
    const R = f * f * (0.5 - 0.3333333333333333 * f);
    return k === 0 ? f - R : k * LN2_HI - (R - k * LN2_LO - f);
  }
  const s = f / (2 + f);
  const z = s * s;
  const w = z * z;
  const t1 = w * (LG2 + w * (LG4 + w * LG6));
  const t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
  const R = t2 + t1;
  if (((hx - 0x6147a) | (0x6b851 - hx)) > 0) {
    const hfsq = 0.5 * f * f;
    if (k === 0) return f - (hfsq - s * (hfsq + R));
    return k * LN2_HI - (hfsq - (s * (hfsq + R) + k * LN2_LO) - f);
  }
  if (k === 0) return f - s * (f - R);
  return k * LN2_HI - (s * (f - R) - k * LN2_LO - f);
}

// ---- atan and atan2.

/** |x| from which atan x is ±π/2 to the bit: 2^66. Below 2^-27, atan x = x. */
const ATAN_FLAT = fromWords(0x44100000, 0);

/** The arc tangent of x, rad, as fdlibm computes it. Its coefficients are written out: read from
 *  named constants, the function would grow past what an engine inlines. */
export function atan(x: number): number {
  const ax = Math.abs(x);
  if (!(ax < ATAN_FLAT)) {
    if (Number.isNaN(x)) return x + x; // NaN
    return x > 0 ? 1.5707963267948966 : -1.5707963267948966; // ±(π/2 + its low part), rounded
  }
  // atan x = atan(c) + atan(t) for the nearest of c = ½, 1, 3/2, ∞ (hi + lo = atan c), or t = x.
  let hi = 0;
  let lo = 0;
  let t = x;
  if (ax < 0.4375) {
    if (ax < TWO_MINUS27) return x;
  } else if (ax < 0.6875) {
    hi = 0.4636476090008061;
    lo = 2.2698777452961687e-17;
    t = (2 * ax - 1) / (2 + ax);
  } else if (ax < 1.1875) {
    hi = 0.7853981633974483;
    lo = 3.061616997868383e-17;
    t = (ax - 1) / (ax + 1);
  } else if (ax < 2.4375) {
    hi = 0.982793723247329;
    lo = 1.3903311031230998e-17;
    t = (ax - 1.5) / (1 + 1.5 * ax);
  } else {
    hi = 1.5707963267948966;
    lo = 6.123233995736766e-17;
    t = -1 / ax;
  }
  const z = t * t;
  const w = z * z;
  // The odd and even coefficients of the series in t², summed apart.
  const s1 =
    z *
    (0.3333333333333293 +
      w *
        (0.14285714272503466 +
          w * (0.09090887133436507 + w * (0.06661073137387531 + w * (0.049768779946159324 + w * 0.016285820115365782)))));
  const s2 =
    w *
    (-0.19999999999876483 +
      w * (-0.11111110405462356 + w * (-0.0769187620504483 + w * (-0.058335701337905735 + w * -0.036531572744216916))));
  if (hi === 0) return t - t * (s1 + s2);
  const r = hi - (t * (s1 + s2) - lo - t);
  return x < 0 ? -r : r;
}

const PI = Math.PI;
const PI_LO = 1.2246467991473532e-16;
const PI_O_2 = 1.5707963267948966;
const PI_O_4 = 0.7853981633974483;

/** The angle of the point (x, y) from the +x axis, rad in [−π, π], as fdlibm computes it. */
export function atan2(y: number, x: number): number {
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  // Zeros, infinities, NaN and x = 1 apart: the common case stays small enough to inline.
  if (!(ax < Infinity && ay < Infinity) || ax === 0 || ay === 0 || x === 1) return atan2Special(y, x);
  const hx = highWord(x);
  // fdlibm compares the high words' difference, mantissa bits and all, not the exponents alone.
  const k = ((highWord(y) & 0x7fffffff) - (hx & 0x7fffffff)) >> 20;
  let z: number;
  let quadrant = (y < 0 ? 1 : 0) | (x < 0 ? 2 : 0);
  if (k > 60) {
    // |y/x| > 2^60
    z = PI_O_2 + 0.5 * PI_LO;
    quadrant &= 1;
  } else if (hx < 0 && k < -60) {
    z = 0; // 0 > |y|/x > −2^-60
  } else {
    z = atan(Math.abs(y / x));
  }
  switch (quadrant) {
    case 0:
      return z;
    case 1:
      return -z;
    case 2:
      return PI - (z - PI_LO);
    default:
      return z - PI_LO - PI;
  }
}

/** atan2 where x or y is 0, ±∞ or NaN, or x is 1. */
function atan2Special(y: number, x: number): number {
  if (Number.isNaN(x) || Number.isNaN(y)) return x + y;
  if (x === 1) return atan(y);
  // 2·sign(x) + sign(y), the signs of zeros too.
  const m = (y < 0 || Object.is(y, -0) ? 1 : 0) | (x < 0 || Object.is(x, -0) ? 2 : 0);
  if (y === 0) {
    if (m < 2) return y;
    return m === 2 ? PI : -PI;
  }
  if (x === 0) return y < 0 ? -PI_O_2 : PI_O_2;
  if (!(Math.abs(x) < Infinity)) {
    const angle = Math.abs(y) === Infinity ? (m < 2 ? PI_O_4 : 3 * PI_O_4) : m < 2 ? 0 : PI;
    return m % 2 === 1 ? -angle : angle;
  }
  return y < 0 ? -PI_O_2 : PI_O_2; // y = ±∞
}

/** √(x² + y²), as V8's Math.hypot computes it for two arguments: each scaled by the larger
 *  magnitude, their squares summed (its Kahan compensation is exactly 0 for two terms). */
export function hypot(x: number, y: number): number {
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  if (ax === Infinity || ay === Infinity) return Infinity;
  if (Number.isNaN(ax) || Number.isNaN(ay)) return NaN;
  const max = Math.max(ax, ay);
  if (max === 0) return 0;
  const a = ax / max;
  const b = ay / max;
  return Math.sqrt(a * a + b * b) * max;
}

/** √(x² + y² + z²), as V8's Math.hypot computes it for three arguments: each scaled by the
 *  largest magnitude, their squares summed in order with Kahan's compensation. */
export function hypot3(x: number, y: number, z: number): number {
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  const az = Math.abs(z);
  if (ax === Infinity || ay === Infinity || az === Infinity) return Infinity;
  if (Number.isNaN(ax) || Number.isNaN(ay) || Number.isNaN(az)) return NaN;
  const max = Math.max(ax, ay, az);
  if (max === 0) return 0;
  const a = ax / max;
  const b = ay / max;
  const c = az / max;
  // The first term is summed exactly (its compensation is 0); then Kahan's steps.
  let sum = a * a;
  let summand = b * b;
  let preliminary = sum + summand;
  const compensation = preliminary - sum - summand;
  sum = preliminary;
  summand = c * c - compensation;
  preliminary = sum + summand;
  return Math.sqrt(preliminary) * max;
}

// ---- pow: x^y = 2^(y·log2 x), log2 x and the product carried in two parts each.

const POW_BP = [1, 1.5];
const POW_DP_H = [0, 0.5849624872207642]; // log2(1.5), high part
const POW_DP_L = [0, 1.350039202129749e-8]; // and its tail
const TWO53 = 9007199254740992;
const HUGE = 1e300;
const TINY = 1e-300;
const L1 = 0.5999999999999946;
const L2 = 0.4285714285785502;
const L3 = 0.33333332981837743;
const L4 = 0.272728123808534;
const L5 = 0.23066074577556175;
const L6 = 0.20697501780033842;
const LN2_H = 0.6931471824645996;
const LN2_L = -1.904654299957768e-9;
const OVT = 8.008566259537294e-17; // −(1024 − log2(overflow + ½ ulp))
const CP = 0.9617966939259756; // 2/(3·ln2)
const CP_H = 0.9617967009544373;
const CP_L = -7.028461650952758e-9;
const IVLN2_H = 1.4426950216293335;
const IVLN2_L = 1.9259629911266175e-8;

/** x with its low half replaced by 0. */
function withoutLowWord(x: number): number {
  word[0] = x;
  halves[0] = 0;
  return word[0]!;
}

/** x^y (the ** operator), as Node 20's V8 computes it: fdlibm's method, with JavaScript's special
 *  cases (NaN for y NaN and for (±1)^±∞). */
export function pow(x: number, y: number): number {
  if (Number.isNaN(y) || (Math.abs(x) === 1 && Math.abs(y) === Infinity)) return NaN;
  const hx = highWord(x);
  const lx = lowWord(x);
  const hy = highWord(y);
  const ly = lowWord(y);
  let ix = hx & 0x7fffffff;
  const iy = hy & 0x7fffffff;
  if ((iy | ly) === 0) return 1; // y = ±0
  if (hx === 0x3ff00000 && lx === 0) return 1; // x = 1
  if (ix > 0x7ff00000 || (ix === 0x7ff00000 && lx !== 0)) return NaN; // x NaN
  // Whether y is an integer, odd (1) or even (2), when x < 0.
  let yIsInt = 0;
  if (hx < 0) {
    if (iy >= 0x43400000) yIsInt = 2;
    else if (iy >= 0x3ff00000) {
      const k = (iy >> 20) - 0x3ff;
      if (k > 20) {
        const j = ly >>> (52 - k);
        if ((j << (52 - k)) >>> 0 === ly) yIsInt = 2 - (j & 1);
      } else if (ly === 0) {
        const j = iy >> (20 - k);
        if (j << (20 - k) === iy) yIsInt = 2 - (j & 1);
      }
    }
  }
  if (ly === 0) {
    if (iy === 0x7ff00000) {
      // y = ±∞ (|x| ≠ 1 here)
      if (ix >= 0x3ff00000) return hy >= 0 ? y : 0;
      return hy < 0 ? -y : 0;
    }
    if (iy === 0x3ff00000) return hy < 0 ? 1 / x : x; // y = ±1
    if (hy === 0x40000000) return x * x; // y = 2
    if (hy === 0x3fe00000 && hx >= 0) return Math.sqrt(x); // y = ½, x ≥ +0
  }
  let ax = Math.abs(x);
  if (lx === 0 && (ix === 0x7ff00000 || ix === 0 || ix === 0x3ff00000)) {
    // x = ±0, ±∞ or −1
    let z = hy < 0 ? 1 / ax : ax;
    if (hx < 0) {
      if (((ix - 0x3ff00000) | yIsInt) === 0)
        z = NaN; // (−1)^non-integer
      else if (yIsInt === 1) z = -z;
    }
    return z;
  }
  const negativeX = hx < 0;
  if (negativeX && yIsInt === 0) return NaN; // (x < 0)^non-integer
  const sign = negativeX && yIsInt === 1 ? -1 : 1;
  let t1: number;
  let t2: number;
  if (iy > 0x41e00000) {
    // |y| > 2^31
    if (iy > 0x43f00000) {
      // |y| > 2^64: it must overflow or underflow
      if (ix <= 0x3fefffff) return hy < 0 ? HUGE * HUGE : TINY * TINY;
      if (ix >= 0x3ff00000) return hy > 0 ? HUGE * HUGE : TINY * TINY;
    }
    if (ix < 0x3fefffff) return hy < 0 ? sign * HUGE * HUGE : sign * TINY * TINY;
    if (ix > 0x3ff00000) return hy > 0 ? sign * HUGE * HUGE : sign * TINY * TINY;
    // |1 − x| ≤ 2^-20: log(x) by its series to x⁴.
    const t = ax - 1;
    const w = t * t * (0.5 - t * (3.3333333333333331e-1 - t * 0.25));
    const u = IVLN2_H * t;
    const v = t * IVLN2_L - w * INV_LN2;
    t1 = withoutLowWord(u + v);
    t2 = v - (t1 - u);
  } else {
    let n = 0;
    if (ix < 0x00100000) {
      // subnormal x
      ax *= TWO53;
      n -= 53;
      ix = highWord(ax);
    }
    n += (ix >> 20) - 0x3ff;
    const j = ix & 0x000fffff;
    ix = j | 0x3ff00000;
    // x's mantissa reduced to [√(3/2)/…, √3): against 1 (k = 0) or 1.5 (k = 1).
    let k: number;
    if (j <= 0x3988e) k = 0;
    else if (j < 0xbb67a) k = 1;
    else {
      k = 0;
      n += 1;
      ix -= 0x00100000;
    }
    ax = withHighWord(ax, ix);
    // ss = s_h + s_l = (x − bp)/(x + bp)
    const u = ax - POW_BP[k]!;
    const v = 1 / (ax + POW_BP[k]!);
    const ss = u * v;
    const sH = withoutLowWord(ss);
    const tH0 = fromWords(((ix >> 1) | 0x20000000) + 0x00080000 + (k << 18), 0);
    const tL0 = ax - (tH0 - POW_BP[k]!);
    const sL = v * (u - sH * tH0 - sH * tL0);
    // log(ax)
    let s2 = ss * ss;
    let r = s2 * s2 * (L1 + s2 * (L2 + s2 * (L3 + s2 * (L4 + s2 * (L5 + s2 * L6)))));
    r += sL * (sH + ss);
    s2 = sH * sH;
    const tH = withoutLowWord(3 + s2 + r);
    const tL = r - (tH - 3 - s2);
    const u2 = sH * tH;
    const v2 = sL * tH + tL * ss;
    const pH = withoutLowWord(u2 + v2);
    const pL = v2 - (pH - u2);
    const zH = CP_H * pH;
    const zL = CP_L * pH + pL * CP + POW_DP_L[k]!;
    // log2(ax) = n + dp_h + z_h + z_l
    const t = n;
    t1 = withoutLowWord(zH + zL + POW_DP_H[k]! + t);
    t2 = zL - (t1 - t - POW_DP_H[k]! - zH);
  }
  // (y1 + y2)·(t1 + t2), y1 y's high part.
  const y1 = withoutLowWord(y);
  const pL = (y - y1) * t1 + y * t2;
  let pH = y1 * t1;
  let z = pL + pH;
  let j = highWord(z);
  const i = lowWord(z);
  if (j >= 0x40900000) {
    // z ≥ 1024
    if (((j - 0x40900000) | i) !== 0) return sign * HUGE * HUGE;
    if (pL + OVT > z - pH) return sign * HUGE * HUGE;
  } else if ((j & 0x7fffffff) >= 0x4090cc00) {
    // z ≤ −1075
    if (((j - 0xc090cc00) | i) !== 0) return sign * TINY * TINY;
    if (pL <= z - pH) return sign * TINY * TINY;
  }
  // 2^(p_h + p_l)
  const iz = j & 0x7fffffff;
  let k = (iz >> 20) - 0x3ff;
  let n = 0;
  if (iz > 0x3fe00000) {
    // |z| > ½: n = [z + ½]
    n = j + (0x00100000 >> (k + 1));
    k = ((n & 0x7fffffff) >> 20) - 0x3ff;
    const t = fromWords(n & ~(0x000fffff >> k), 0);
    n = ((n & 0x000fffff) | 0x00100000) >> (20 - k);
    if (j < 0) n = -n;
    pH -= t;
  }
  const t = withoutLowWord(pL + pH);
  const u = t * LN2_H;
  const v = (pL - (t - pH)) * Math.LN2 + t * LN2_L;
  z = u + v;
  const w = v - (z - u);
  const tt = z * z;
  const q = z - tt * (P1 + tt * (P2 + tt * (P3 + tt * (P4 + tt * P5))));
  // V8's own grouping, not fdlibm's (z·q)/(q − 2) − (w + z·w): its results are the ones to match.
  const r = (z * q) / (q - 2 - (w + z * w));
  z = 1 - (r - z);
  j = highWord(z) + (n << 20);
  if (j >> 20 <= 0)
    z = scaleByPowerOfTwo(z, n); // subnormal result
  else z = withHighWord(z, j);
  return sign * z;
}
