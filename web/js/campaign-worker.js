// A campaign worker: the same wasm core as the page, running the ids it is handed and
// posting each row back. Messages in: {spec} (once), then {ids: [...]}; out: {ready, total},
// {row}, {done: ids.length} after each batch, or {error}.
import init, { Campaign } from '../pkg/ftc_wasm.js';

let campaign = null;
const loaded = init();

self.onmessage = async (ev) => {
  try {
    await loaded;
    const m = ev.data;
    if (m.spec !== undefined) {
      campaign?.free();
      campaign = new Campaign(m.spec);
      self.postMessage({ ready: true, total: campaign.total() });
      return;
    }
    if (!campaign) throw new Error('campaign worker: no spec was sent before the ids');
    for (const id of m.ids) self.postMessage({ row: JSON.parse(campaign.runJson(id)) });
    self.postMessage({ done: m.ids.length });
  } catch (e) {
    self.postMessage({ error: e?.message ?? String(e) });
  }
};
