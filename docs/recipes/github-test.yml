# Screenshot tests on a GitHub Actions matrix: three jobs each test a third of scenes/ and
# upload their report; the merge job joins the reports into one unsharded run's table and exit
# code. The shards balance by the durations the last merge wrote (a first run splits by count).
name: screenshots

on: [push, pull_request]

jobs:
  test:
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false # every shard runs, so the merge sees every failure
      matrix:
        shard: [1, 2, 3]
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
          cache: npm
      - run: npm ci
      # Ubuntu runners have Google Chrome, which raylab finds (or set CHROME_PATH).
      # The last merge's durations, if any (a first run has none: it splits by count).
      - uses: actions/cache/restore@v4
        with:
          path: durations.json
          key: raylab-durations-${{ github.run_id }}
          restore-keys: raylab-durations-
      # shard: one of 3, from the matrix
      - run: npx raylab test scenes --shard ${{ matrix.shard }}/3 --report json --durations durations.json
      - uses: actions/upload-artifact@v4
        if: ${{ !cancelled() }}
        with:
          name: raylab-report-${{ matrix.shard }}
          path: scenes/raylab-report-${{ matrix.shard }}-of-3.json
      - uses: actions/upload-artifact@v4
        if: failure()
        with:
          name: raylab-failures-${{ matrix.shard }}
          path: scenes/__output__/

  merge:
    if: ${{ !cancelled() }}
    needs: test
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
          cache: npm
      - run: npm ci
      - uses: actions/download-artifact@v4
        with:
          pattern: raylab-report-*
          path: reports/
          merge-multiple: true
      # merge: one table, one exit code
      - run: npx raylab test --merge reports/ --durations durations.json
      # The durations the next run's shards balance by.
      - uses: actions/cache/save@v4
        if: ${{ !cancelled() }}
        with:
          path: durations.json
          key: raylab-durations-${{ github.run_id }}
