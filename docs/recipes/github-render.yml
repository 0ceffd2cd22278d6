# A video rendered by a GitHub Actions matrix: each job renders its shard of the frames into a
# chunk, uploaded as an artifact; the join job downloads them all and joins them without
# encoding again. Ubuntu runners have Google Chrome, which raylab finds (or set CHROME_PATH).
name: render
on: workflow_dispatch
jobs:
  shard:
    runs-on: ubuntu-latest
    strategy:
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with: { node-version: 20, cache: npm }
      - run: npm ci
      # shard: one of 4, from the matrix
      - run: npx raylab render scenes/scene.glsl --size 1280x720 --fps 30 --frames 0:120 --shard ${{ matrix.shard }}/4 -o chunks/part-${{ matrix.shard }}.webm
      - uses: actions/upload-artifact@v4
        with: { name: "chunk-${{ matrix.shard }}", path: chunks/ }
  join:
    needs: shard
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with: { node-version: 20, cache: npm }
      - run: npm ci
      - uses: actions/download-artifact@v4
        with: { pattern: "chunk-*", path: chunks, merge-multiple: true }
      # join: the chunks, without encoding again
      - run: npx raylab render --join chunks -o scene.webm
      - uses: actions/upload-artifact@v4
        with: { name: video, path: scene.webm }
