#!/usr/bin/env python3
"""Writes a tiny YOLO-shaped ONNX model for the DnnDetector tests.

The network ignores the image content: its output is a known constant tensor of
candidate boxes (in network-input pixels). The graph still consumes its input the way
a detection head does: GlobalAveragePool -> 1x1 Conv with zero weights whose bias is
the constant -> Reshape to the YOLO output layout (OpenCV 4.6's importer rejects a
broadcast Add of a constant, hence the Conv bias). Usage:
  make_tiny_yolo.py OUT.onnx v5|v8 INPUT_SIZE BOXES_JSON
BOXES_JSON: a list of [cx, cy, w, h, objectness, class scores...] rows (v8 ignores
objectness). Exit code 3 when the onnx module is missing (the test then skips).
"""
import json
import sys

try:
    import numpy as np
    import onnx
    from onnx import TensorProto, helper, numpy_helper
except ImportError as error:
    print(f"make_tiny_yolo.py: {error}", file=sys.stderr)
    sys.exit(3)


def main():
    out_path, layout, size, rows = sys.argv[1], sys.argv[2], int(sys.argv[3]), json.loads(sys.argv[4])
    table = np.array(rows, dtype=np.float32)  # N x (5 + C)
    if layout == "v5":
        constant = table[None, :, :]                               # 1 x N x (5 + C)
    elif layout == "v8":
        constant = np.delete(table, 4, axis=1).T[None, :, :]       # 1 x (4 + C) x N
    else:
        raise SystemExit(f"make_tiny_yolo.py: layout {layout!r} must be v5 or v8")
    channels = int(constant.size)
    nodes = [
        helper.make_node("GlobalAveragePool", ["images"], ["pooled"]),           # 1 x 3 x 1 x 1
        helper.make_node("Conv", ["pooled", "weights", "bias"], ["head"], kernel_shape=[1, 1]),
        helper.make_node("Reshape", ["head", "layout"], ["output0"]),
    ]
    initializers = [
        numpy_helper.from_array(np.zeros((channels, 3, 1, 1), dtype=np.float32), "weights"),
        numpy_helper.from_array(constant.reshape(-1).astype(np.float32), "bias"),
        numpy_helper.from_array(np.array(constant.shape, dtype=np.int64), "layout"),
    ]
    graph = helper.make_graph(
        nodes, "tiny_yolo",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])],
        [helper.make_tensor_value_info("output0", TensorProto.FLOAT, list(constant.shape))],
        initializers)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)])
    model.ir_version = 6
    onnx.checker.check_model(model)
    onnx.save(model, out_path)


if __name__ == "__main__":
    main()
