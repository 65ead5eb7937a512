# Placeholder replaced by the wasm core test target.
