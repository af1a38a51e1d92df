"""Tiny hand-built ONNX models for the submission tests (valid, NaN-emitting, wrong shape)."""

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper


def raster_model(path, kind="zero", opset=18):
    """uint8 (N, 100, 100, 5) → float (N,): "zero" (0), "nan" (0/0), "wide" (N, 2)."""
    inp = helper.make_tensor_value_info("obs", TensorProto.UINT8, ["N", 100, 100, 5])
    out = helper.make_tensor_value_info("a_plus", TensorProto.FLOAT, None)
    axes = numpy_helper.from_array(np.array([1, 2, 3], np.int64), "axes")
    zero = numpy_helper.from_array(np.array(0.0, np.float32), "zero")
    nodes = [
        helper.make_node("Cast", ["obs"], ["x"], to=TensorProto.FLOAT),
        helper.make_node("ReduceMean", ["x", "axes"], ["m"], keepdims=0),
        helper.make_node("Mul", ["m", "zero"], ["z"]),
    ]
    if kind == "zero":
        nodes.append(helper.make_node("Identity", ["z"], ["a_plus"]))
    elif kind == "nan":
        nodes.append(helper.make_node("Div", ["z", "z"], ["a_plus"]))
    elif kind == "wide":
        nodes += [helper.make_node("Unsqueeze", ["z", "one"], ["zu"]),
                  helper.make_node("Concat", ["zu", "zu"], ["a_plus"], axis=1)]  # fmt: skip
    inits = [axes, zero]
    if kind == "wide":
        inits.append(numpy_helper.from_array(np.array([1], np.int64), "one"))
    graph = helper.make_graph(nodes, "raster_policy", [inp], [out], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", opset)])
    model.ir_version = 8
    onnx.save(model, str(path))
    return path
