<class_libraries>
</class_libraries>
