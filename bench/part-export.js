// The bench's `export` part: frames of output per second when a demo is recorded at
// 1280×720 (src/export: each frame rendered in tiles, then encoded to WebM), one sample a
// pixel and four, and a still's time, for two demos (a quick run: csg, 2 frames at 640×360,
// still more than one tile).
const DEMOS = ['csg', 'walker'];
const SIZE = { width: 1280, height: 720 };
const QUICK = { demos: ['csg'], size: { width: 640, height: 360 }, frames: 2 };

export async function measureExport(bench) {
  const { demos, size, frames } = bench.quick ? QUICK : { demos: DEMOS, size: SIZE, frames: 12 };
  const rows = [];
  for (const slug of demos) {
    const page = await bench.open(`demos/${slug}/`);
    for (const spp of [1, 4]) {
      const result = await page.evaluate(
        async ({ size, spp, frames }) => {
          const exporter = await window.raylab.exporter();
          const { stage } = window.raylab;
          await exporter.snapshot(stage, { ...size, spp }); // loads the encoders, links the export shader
          let started = performance.now();
          await exporter.snapshot(stage, { ...size, spp });
          const still = performance.now() - started;
          started = performance.now();
          const video = await exporter.record(stage, { ...size, spp, fps: 30, duration: frames / 30, format: 'webm' });
          return { still, record: performance.now() - started, bytes: video.size };
        },
        { size, spp, frames },
      );
      const fps = frames / (result.record / 1000);
      rows.push({
        id: `export:${slug}:${spp}`,
        slug,
        spp,
        frames,
        ...size,
        fps,
        stillMs: result.still,
        bytes: result.bytes,
      });
      bench.log(
        `export ${slug} spp ${spp}: ${fps.toFixed(2)} frames/s of WebM, a still in ${result.still.toFixed(0)} ms`,
      );
    }
    await page.close();
  }
  return rows;
}
