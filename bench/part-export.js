// The bench's `export` part: frames of output per second when a demo is recorded at
// 1280×720 (src/export: each frame rendered in tiles, then encoded to WebM), one sample a
// pixel and four, and a still's time, for two demos.
const DEMOS = ['csg', 'walker'];
const SIZE = { width: 1280, height: 720 };

export async function measureExport(bench) {
  const rows = [];
  for (const slug of DEMOS) {
    const page = await bench.open(`demos/${slug}/`);
    for (const spp of [1, 4]) {
      const frames = bench.quick ? 4 : 12;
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
        { size: SIZE, spp, frames },
      );
      const fps = frames / (result.record / 1000);
      rows.push({ id: `export:${slug}:${spp}`, slug, spp, frames, fps, stillMs: result.still, bytes: result.bytes });
      bench.log(
        `export ${slug} spp ${spp}: ${fps.toFixed(2)} frames/s of WebM, a still in ${result.still.toFixed(0)} ms`,
      );
    }
    await page.close();
  }
  return rows;
}
