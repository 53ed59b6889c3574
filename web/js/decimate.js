// Min/max decimation for the live charts: the horizon is cut into a fixed number of buckets;
// each bucket gives two points per series, its minimum and its maximum in time order, so
// peaks survive and every chart draws ~2·buckets points whatever the run length. Buckets
// that are complete are never recomputed: a frame costs only the new samples.

export class Decimator {
  /** `total`: samples in the horizon; `buckets`: how many buckets to cut it into; `count`:
   * number of series. */
  constructor(total, buckets, count) {
    this.size = Math.max(1, Math.ceil(total / Math.max(1, buckets)));
    this.count = count;
    this.x = [];
    this.ys = Array.from({ length: count }, () => []);
    this.complete = 0; // buckets whose samples are all in
  }

  /** `t`: time samples; `series[j]`: samples of series j (may be shorter than `t`, or null,
   * which gives gaps). Returns `[x, y0, y1, …]` for uPlot. */
  update(t, series) {
    const n = t.length;
    const size = this.size;
    const keep = 2 * this.complete;
    this.x.length = keep;
    for (const y of this.ys) y.length = keep;
    let b = this.complete;
    for (let a = b * size; a < n; a += size, b++) {
      const end = Math.min(n, a + size);
      this.x.push(t[a], t[end - 1]);
      for (let j = 0; j < this.count; j++) {
        const s = series[j];
        const y = this.ys[j];
        if (!s || a >= s.length) {
          y.push(null, null);
          continue;
        }
        const e = Math.min(end, s.length);
        let lo = a;
        let hi = a;
        for (let k = a + 1; k < e; k++) {
          const v = s[k];
          if (v < s[lo]) lo = k;
          if (v > s[hi]) hi = k;
        }
        if (lo <= hi) y.push(s[lo], s[hi]);
        else y.push(s[hi], s[lo]);
      }
      if (end - a === size) this.complete = b + 1;
    }
    return [this.x, ...this.ys];
  }
}
