// Min/max decimation for the live charts: the horizon is cut into a fixed number of buckets;
// each bucket gives two points per series, its minimum and its maximum in time order, so
// peaks survive and every chart draws ~2·buckets points whatever the run length. A bucket
// is recomputed only until all its samples are in: a frame costs only the new samples.

export class Decimator {
  /** `total`: samples in the horizon; `buckets`: how many buckets to cut it into; `count`:
   * number of series. */
  constructor(total, buckets, count) {
    this.size = Math.max(1, Math.ceil(total / Math.max(1, buckets)));
    this.count = count;
    this.x = [];
    this.ys = Array.from({ length: count }, () => []);
    this.complete = 0; // buckets of x whose samples are all in
    this.done = new Array(count).fill(0); // the same, per series
  }

  /** `t`: time samples; `series[j]`: samples of series j (may be shorter than `t`, or null,
   * which gives gaps). Returns `[x, y0, y1, …]` for uPlot. */
  update(t, series) {
    const n = t.length;
    const size = this.size;
    const buckets = Math.ceil(n / size);
    this.x.length = 2 * this.complete;
    for (let b = this.complete; b < buckets; b++) {
      const a = b * size;
      const end = Math.min(n, a + size);
      this.x.push(t[a], t[end - 1]);
      if (end - a === size) this.complete = b + 1;
    }
    for (let j = 0; j < this.count; j++) {
      const s = series[j];
      const y = this.ys[j];
      const len = s ? Math.min(s.length, n) : 0;
      y.length = 2 * this.done[j];
      for (let b = this.done[j]; b < buckets; b++) {
        const a = b * size;
        if (a >= len) {
          y.push(null, null);
          continue;
        }
        const e = Math.min(len, a + size);
        let lo = a;
        let hi = a;
        for (let k = a + 1; k < e; k++) {
          const v = s[k];
          if (v < s[lo]) lo = k;
          if (v > s[hi]) hi = k;
        }
        if (lo <= hi) y.push(s[lo], s[hi]);
        else y.push(s[hi], s[lo]);
        if (e - a === size) this.done[j] = b + 1;
      }
    }
    return [this.x, ...this.ys];
  }
}
