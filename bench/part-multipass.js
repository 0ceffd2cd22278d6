// The bench's `multipass` part: a Shadertoy program's frame (the reaction demo: Buffers A–D
// and Image) against the sum of its passes drawn one at a time (timeChain in
// src/runtime/profile.js), at the bench's size. The claim: a frame costs the sum of its
// draws plus at most 10%.
export async function measureMultipass(bench) {
  const page = await bench.open('demos/reaction/');
  const result = await page.evaluate(async (rounds) => {
    const profile = await window.raylab.profile();
    return profile.timeChain(window.raylab.stage, rounds);
  }, bench.rounds);
  await page.close();
  bench.log(
    `multipass: frame ${result.frame.toFixed(2)} ms, passes ${result.sum.toFixed(2)} ms, overhead ${(result.overhead * 100).toFixed(1)}%`,
  );
  return result;
}
