,:
-model: cube
